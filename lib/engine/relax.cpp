#include "engine/relax.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include "measures/packing.hpp"

namespace anisogran {

RelaxMethod parse_relax_method(const std::string& word) {
  if (word == "damped") return RelaxMethod::damped_dynamics;
  if (word == "fire") return RelaxMethod::fire;
  if (word == "hybrid") return RelaxMethod::hybrid;
  throw Error("relaxation method '" + word + "'; expected 'damped', 'fire' or 'hybrid'");
}

std::string to_string(RelaxMethod method) {
  switch (method) {
    case RelaxMethod::fire:
      return "fire";
    case RelaxMethod::hybrid:
      return "hybrid";
    case RelaxMethod::damped_dynamics:
      break;
  }
  return "damped";
}

namespace {

double ratio(double numerator, double denominator) {
  if (numerator == 0) return 0.0;
  if (denominator == 0) return std::numeric_limits<double>::infinity();
  return numerator / denominator;
}

bool holds(const EquilibriumRatios& ratios, const RelaxCriteria& criteria) {
  return ratios.kinetic_ratio < criteria.kinetic_ratio && ratios.force_ratio < criteria.force_ratio;
}

// FIRE's standard parameters (Bitzek et al. 2006).
constexpr int kFireMinimumSteps = 5;
constexpr double kFireIncrease = 1.1;
constexpr double kFireDecrease = 0.5;
constexpr double kFireAlphaStart = 0.1;
constexpr double kFireAlphaShrink = 0.99;
constexpr double kFireMaximumStepFactor = 10.0;
// An absolute bound on FIRE's step: 10 dt alone exceeds the stability limit of velocity Verlet
// on a dense contact network (whose highest frequency is a few times a single pair's) once the
// scene's step is above ~0.03 t_c: at the allowed 0.1-0.2 t_c, FIRE's 1-2 t_c blew up a
// relaxation at nu = 0.72 (docs/hard_cases.md). 0.2 t_c,min is FIRE's step at the default
// fraction 0.02, which is unchanged.
constexpr double kFireMaximumContactFraction = kMaximumRelaxTimeStepFraction;

}  // namespace

EquilibriumRatios equilibrium_ratios(const Simulation& simulation, double reference_overlap) {
  const PackingState state = simulation.state();
  // The floors are those of a pair of mean radius (R' = <r>/2) at the reference overlap.
  const double radius = mean_radius(state.particles);
  const double delta_ref = reference_overlap * radius;
  const NormalLaw& law = *simulation.scene().normal;
  const double energy_floor = static_cast<double>(simulation.size()) *
                              law.elastic_energy(delta_ref, effective_radius(radius, radius));
  return {ratio(simulation.kinetic_energy(), std::max(simulation.elastic_energy(), energy_floor)),
          ratio(simulation.max_unbalanced_force(),
                std::max(simulation.mean_contact_force(),
                         law.elastic_force(delta_ref, effective_radius(radius, radius))))};
}

RelaxResult relax(Simulation& simulation, RelaxMethod method, const RelaxCriteria& criteria,
                  Checkpoints* checkpoints) {
  if (criteria.check_interval < 1 || criteria.max_steps < 0)
    throw Error("relax: check_interval must be >= 1 and max_steps >= 0");
  if (!(criteria.time_step_fraction >= 0 &&
        criteria.time_step_fraction <= kMaximumRelaxTimeStepFraction))
    throw Error("relax: time step fraction " + exact_number(criteria.time_step_fraction) +
                " of the contact duration; expected 0 (the scene's step) or at most " +
                exact_number(kMaximumRelaxTimeStepFraction));
  Cursor none;
  Cursor& cursor = checkpoints ? checkpoints->cursor : none;
  const bool resumed = cursor.count("relax.steps") > 0;
  if (!resumed) simulation.set_strain_path(StrainPath());  // (done before the checkpoint)
  const auto safe_point = [&] {
    if (checkpoints) checkpoints->safe_point(simulation);
  };
  RelaxResult result;
  result.steps = resumed ? static_cast<std::int64_t>(cursor.at("relax.steps")) : 0;
  const auto stop = [&](const Simulation& s) {
    result.ratios = equilibrium_ratios(s, criteria.reference_overlap);
    return holds(result.ratios, criteria);
  };
  // Hybrid: the damped phase is over once FIRE's variables are in the cursor (a resumed run) or
  // at the first check below the switch ratio.
  const bool fire_started = resumed && cursor.count("relax.fire_step") > 0;
  // The simulation's own step, restored at the end: a run resumed from a checkpoint was saved
  // at the relaxation's step (damped phase at time_step_fraction, or FIRE's) and takes it from
  // the cursor.
  const double md_step = resumed && cursor.count("relax.md_step") > 0 ? cursor.at("relax.md_step")
                                                                      : simulation.time_step();
  const auto damped_done = [&](const Simulation& s) {
    if (stop(s)) return true;
    return method == RelaxMethod::hybrid &&
           result.ratios.kinetic_ratio < criteria.switch_kinetic_ratio;
  };
  if (method != RelaxMethod::fire && !fire_started) {
    const double damped_step =
        criteria.time_step_fraction > 0
            ? criteria.time_step_fraction * simulation.smallest_contact_duration()
            : md_step;
    // (a resumed run already has it: changing nothing keeps the continuation bit for bit)
    if (simulation.time_step() != damped_step) simulation.set_time_step(damped_step);
    // The steps of Simulation::advance_until, with a safe point before each chunk.
    while (result.steps < criteria.max_steps && !damped_done(simulation)) {
      cursor["relax.steps"] = static_cast<double>(result.steps);
      cursor["relax.md_step"] = md_step;
      safe_point();
      const std::int64_t chunk =
          std::min(criteria.check_interval, criteria.max_steps - result.steps);
      simulation.advance(chunk);
      result.steps += chunk;
    }
    if (simulation.time_step() != md_step) simulation.set_time_step(md_step);
  }
  const bool fire_phase =
      method == RelaxMethod::fire ||
      (method == RelaxMethod::hybrid &&
       (fire_started || (!holds(result.ratios, criteria) && result.steps < criteria.max_steps)));
  if (fire_phase) {
    // FIRE's variables; a resumed run takes them from the cursor.
    // (compared with a margin, so that at the default fraction the bound is exactly 10 dt)
    const double contact_bound =
        kFireMaximumContactFraction * simulation.smallest_contact_duration();
    const double max_step = kFireMaximumStepFactor * md_step > contact_bound * (1 + 1e-9)
                                ? std::max(md_step, contact_bound)
                                : kFireMaximumStepFactor * md_step;
    double dt = md_step, alpha = kFireAlphaStart;
    int since_negative = 0;
    bool done = false;
    if (fire_started) {
      dt = cursor.at("relax.fire_step");
      alpha = cursor.at("relax.fire_alpha");
      since_negative = static_cast<int>(cursor.at("relax.fire_since_negative"));
    } else {
      done = stop(simulation);
    }
    while (!done && result.steps < criteria.max_steps) {
      if (checkpoints && result.steps % kStepsBetweenSafePoints == 0) {
        cursor["relax.steps"] = static_cast<double>(result.steps);
        cursor["relax.md_step"] = md_step;
        cursor["relax.fire_step"] = dt;
        cursor["relax.fire_alpha"] = alpha;
        cursor["relax.fire_since_negative"] = since_negative;
        safe_point();
      }
      simulation.advance(1);
      ++result.steps;
      if (simulation.power() > 0) {
        simulation.mix_velocities(alpha);
        if (++since_negative > kFireMinimumSteps) {
          dt = std::min(dt * kFireIncrease, max_step);
          alpha *= kFireAlphaShrink;
        }
      } else {
        dt *= kFireDecrease;
        simulation.zero_velocities();
        alpha = kFireAlphaStart;
        since_negative = 0;
      }
      if (dt != simulation.time_step()) simulation.set_time_step(dt);
      if (result.steps % criteria.check_interval == 0) done = stop(simulation);
    }
    simulation.set_time_step(md_step);
    if (!done) stop(simulation);
  }
  for (auto it = cursor.begin(); it != cursor.end();)
    it = it->first.rfind("relax.", 0) == 0 ? cursor.erase(it) : std::next(it);
  result.stopped_by =
      holds(result.ratios, criteria) ? RelaxStop::equilibrium : RelaxStop::step_limit;
  return result;
}

std::string describe(const RelaxResult& result) {
  std::ostringstream text;
  text << (result.stopped_by == RelaxStop::equilibrium ? "equilibrium" : "step limit reached")
       << " after " << result.steps << " steps (E_kin/E_el = " << result.ratios.kinetic_ratio
       << ", max|f|/<f> = " << result.ratios.force_ratio << ")";
  return text.str();
}

std::map<std::string, double> relax_run_record(const RelaxResult& result) {
  return {{"relax_steps", static_cast<double>(result.steps)},
          {"relax_equilibrium", result.stopped_by == RelaxStop::equilibrium ? 1.0 : 0.0},
          {"relax_kinetic_ratio", result.ratios.kinetic_ratio},
          {"relax_force_ratio", result.ratios.force_ratio}};
}

}  // namespace anisogran
