#include "protocols/shear.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "measures/invariants.hpp"
#include "protocols/path_steps.hpp"
#include "protocols/progress.hpp"
#include "protocols/recorder.hpp"

namespace anisogran {

namespace {

double path_deviatoric_strain(const Vec3& box_strain) {
  return deviatoric_magnitude(Mat3(box_strain.asDiagonal()));
}

struct Stop {
  double deviatoric_strain;
  int leg;
  bool snapshot;
  bool turning_point = false;  // the end of a leg: the series gets a row there
};

// The path cut at every snapshot, in travel order; each snapshot is taken the first time the
// path reaches it.
std::vector<Stop> plan_stops(double start, const ShearOptions& options) {
  std::vector<double> pending = options.snapshot_strains;
  std::vector<Stop> stops;
  double from = start;
  for (std::size_t leg = 0; leg < options.turning_points.size(); ++leg) {
    const double to = options.turning_points[leg];
    if (to == from) {
      std::ostringstream what;
      what << "turning point " << leg + 1 << " (eps_dev = " << to
           << (leg == 0 ? ") is the input's eps_dev" : ") repeats the previous one")
           << ": every leg must have a length";
      // Two equal neighbours are a command-line mistake (exit 2); a first turning point at the
      // input's strain is known only from the input (exit 1).
      if (leg > 0) throw UsageError("--turning-points: " + what.str());
      throw Error("shear: " + what.str());
    }
    const double direction = to > from ? 1.0 : -1.0;
    std::vector<double> on_leg;
    for (auto it = pending.begin(); it != pending.end();) {
      if (direction * (*it - from) > 0 && direction * (to - *it) >= 0) {
        on_leg.push_back(*it);
        it = pending.erase(it);
      } else {
        ++it;
      }
    }
    std::sort(on_leg.begin(), on_leg.end(),
              [&](double a, double b) { return direction * a < direction * b; });
    for (double s : on_leg)
      if (s != to) stops.push_back({s, static_cast<int>(leg), true});
    const bool snapshot_at_turn = std::find(on_leg.begin(), on_leg.end(), to) != on_leg.end();
    stops.push_back({to, static_cast<int>(leg), snapshot_at_turn, true});
    from = to;
  }
  if (!pending.empty()) {
    std::ostringstream message;
    message << "shear: --snapshot at eps_dev = " << pending.front()
            << " is never reached by the path from eps_dev = " << start;
    throw Error(message.str());
  }
  return stops;
}

// The periodic neighbour search needs every box length above twice the interaction range
// 2 r_max + skin. On this path L_y = L_y0 exp(-d/sqrt 2) and L_x = L_x0 exp(+d/sqrt 2) with
// d = eps_dev - eps_dev(start), so the reachable eps_dev form an interval around the start; a
// turning point outside it is refused before any step, naming the option.
void check_box_reach(const PackingState& initial, double start, const ShearOptions& options) {
  const auto& radius = initial.particles.radius;
  if (radius.empty()) return;  // the simulation reports it
  double largest = 0, sum = 0;
  for (double r : radius) {
    largest = std::max(largest, r);
    sum += r;
  }
  const double skin = options.simulation.skin() * sum / static_cast<double>(radius.size());
  const double limit = 2.0 * (2.0 * largest + skin);
  const Vec3& lengths = initial.box.lengths;
  if (!(lengths.x() > limit) || !(lengths.y() > limit)) return;  // the neighbour list reports it
  // A margin of 1e-9 so that a path ending exactly at the bound is refused here, not at a rebuild.
  const double up = start + std::sqrt(2.0) * std::log(lengths.y() / limit) * (1.0 - 1e-9);
  const double down = start - std::sqrt(2.0) * std::log(lengths.x() / limit) * (1.0 - 1e-9);
  for (std::size_t k = 0; k < options.turning_points.size(); ++k) {
    const double to = options.turning_points[k];
    if (to > down && to < up) continue;
    const double d = to - start;
    const bool y_axis = d > 0;
    const double shrunk =
        (y_axis ? lengths.y() : lengths.x()) * std::exp(-std::abs(d) / std::sqrt(2.0));
    std::ostringstream message;
    message << "shear: --to/--turning-points eps_dev = " << to;
    if (options.turning_points.size() > 1) message << " (turning point " << k + 1 << ")";
    message << " would shrink the box to L_" << (y_axis ? 'y' : 'x') << " = " << shrunk
            << " m, not more than twice the interaction range " << limit / 2.0
            << " m (2 r_max + skin): the periodic images would interact; expected eps_dev in ("
            << down << ", " << up << ") from this state (a larger packing reaches further)";
    throw Error(message.str());
  }
}

}  // namespace

ShearResult shear_undrained(const PackingState& initial, const Scene& scene,
                            const ShearOptions& options, const ShearSnapshotCallback& on_snapshot,
                            Checkpoints* checkpoints) {
  if (!(options.strain_rate > 0) || !std::isfinite(options.strain_rate)) {
    std::ostringstream message;
    message << "shear: --rate " << options.strain_rate << " must be a positive strain rate [1/s]";
    throw Error(message.str());
  }
  if (options.turning_points.empty()) throw Error("shear: the path has no turning point (--to)");
  const double start = path_deviatoric_strain(initial.box.strain);
  const std::vector<Stop> stops = plan_stops(start, options);
  check_box_reach(initial, start, options);

  Simulation simulation(initial, scene, options.simulation);
  double path_length = 0;
  double previous = start;
  for (const Stop& stop : stops) {
    path_length += std::abs(stop.deviatoric_strain - previous);
    previous = stop.deviatoric_strain;
  }
  // d eps_dev/dt = sqrt(2) eps_dot on this path.
  const double deviatoric_rate = std::sqrt(2.0) * options.strain_rate;
  std::ostringstream goal;
  goal << "the end of the path (" << path_length << " of eps_dev)";
  const std::int64_t total_steps =
      bounded_path_steps(path_length / deviatoric_rate, simulation.time_step(), "--rate",
                         options.strain_rate, goal.str());
  const std::int64_t interval = options.series_interval > 0
                                    ? options.series_interval
                                    : std::max<std::int64_t>(1, total_steps / 400);

  SeriesRecorder recorder({column::leg});
  recorder.series().attributes["strain_rate"] = exact_number(options.strain_rate);
  recorder.series().attributes["path"] = "undrained pure shear, E_dot = rate diag(-1,+1,0)";
  int leg = 0;
  std::size_t first_stop = 0;
  bool resumed = false;  // the path of the first stop is already set (and maybe followed)
  if (checkpoints) {
    checkpoints->series = &recorder.series();
    resumed = checkpoints->resume_into(simulation, &recorder.series());
    if (resumed) first_stop = static_cast<std::size_t>(checkpoints->cursor.at("shear.stop"));
    if (first_stop >= stops.size()) throw Error("shear: the checkpoint's stop is past the path");
  }
  if (!resumed) recorder.record(simulation, {0.0});
  Progress progress("shear", total_steps, options.quiet);
  const std::int64_t first_step = simulation.step();
  simulation.set_observer(interval, [&](const Simulation& running) {
    const Measurement m = recorder.record(running, {static_cast<double>(leg)});
    std::ostringstream detail;
    detail << "eps_dev = " << m.deviatoric_strain << ", s_dev = " << m.stress_ratio;
    progress.update(running.step() - first_step, detail.str());
  });

  const Vec3 loading_rate(-options.strain_rate, options.strain_rate, 0.0);
  for (std::size_t k = first_stop; k < stops.size(); ++k) {
    const Stop& stop = stops[k];
    leg = stop.leg;
    if (!resumed) {
      const double now = path_deviatoric_strain(simulation.box().strain);
      const double increment = stop.deviatoric_strain - now;
      if (std::abs(increment) > 1e-15) {
        const Vec3 rate = increment > 0 ? loading_rate : Vec3(-loading_rate);
        // eps_yy grows by increment / sqrt(2); the engine ends the segment on it exactly.
        simulation.set_strain_path(StrainPath().then_until(rate, 1, increment / std::sqrt(2.0)));
      }
    }
    resumed = false;
    if (checkpoints) checkpoints->cursor["shear.stop"] = static_cast<double>(k);
    advance_path(simulation, checkpoints);
    if (stop.turning_point) recorder.record(simulation, {static_cast<double>(leg)});
    if (stop.snapshot && on_snapshot) on_snapshot(stop.deviatoric_strain, simulation.state());
  }
  if (checkpoints) checkpoints->series = nullptr;
  simulation.set_observer(0, {});
  return {simulation.state(), recorder.series()};
}

}  // namespace anisogran
