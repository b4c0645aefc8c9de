#include "probes/strain_probe.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "measures/coordination.hpp"
#include "measures/invariants.hpp"

namespace anisogran {

ProbeMode parse_probe_mode(const std::string& word) {
  if (word == "isotropic") return ProbeMode::isotropic;
  if (word == "deviatoric") return ProbeMode::deviatoric;
  throw Error("probe mode '" + word + "'; expected 'isotropic' or 'deviatoric'");
}

std::string to_string(ProbeMode mode) {
  return mode == ProbeMode::isotropic ? "isotropic" : "deviatoric";
}

Vec3 probe_direction(ProbeMode mode) {
  // Deviatoric: diag(-b, b, 0) has eps_dev = Fsgn sqrt(2 J2) = sqrt(2) b (Eq. (devQ)), so a unit
  // eps_dev needs b = 1/sqrt(2).
  if (mode == ProbeMode::deviatoric) return Vec3(-1.0, 1.0, 0.0) / std::sqrt(2.0);
  return Vec3::Constant(1.0 / 3.0);
}

RelaxCriteria probe_relax_criteria() {
  RelaxCriteria criteria;
  criteria.kinetic_ratio = 1e-12;
  criteria.force_ratio = 1e-9;
  criteria.check_interval = 100;
  return criteria;
}

namespace {

// Applied strain of a box strain increment: its projection onto the probe direction, exact for
// a strain along it (isotropic: the volumetric strain; deviatoric: sqrt(2) delta eps_yy).
double applied_strain_of(ProbeMode mode, const Vec3& strain_increment) {
  const Vec3 direction = probe_direction(mode);
  return direction.dot(strain_increment) / direction.squaredNorm();
}

// Pairs of `from` absent from `to`; both sorted by (i, j).
std::int64_t pairs_missing(const ContactList& from, const ContactList& to) {
  const auto before = [](const Contact& a, const Contact& b) {
    return std::pair(a.i, a.j) < std::pair(b.i, b.j);
  };
  std::int64_t missing = 0;
  auto t = to.begin();
  for (const Contact& c : from) {
    while (t != to.end() && before(*t, c)) ++t;
    if (t == to.end() || before(c, *t)) ++missing;
  }
  return missing;
}

void check_sorted(const ContactList& contacts, const char* which) {
  const auto sorted = std::is_sorted(contacts.begin(), contacts.end(), [](auto& a, auto& b) {
    return std::pair(a.i, a.j) < std::pair(b.i, b.j);
  });
  if (!sorted)
    throw Error(std::string("probe response: the ") + which +
                " contact list is not sorted by (i, j)");
}

}  // namespace

ProbeResponse probe_response(const Measurement& reference, const ContactList& reference_contacts,
                             const Measurement& probed, const ContactList& probed_contacts) {
  check_sorted(reference_contacts, "reference");
  check_sorted(probed_contacts, "probed");
  ProbeResponse r;
  r.scaled_pressure = probed.scaled_pressure - reference.scaled_pressure;
  r.scaled_deviatoric_stress = probed.scaled_deviatoric_stress - reference.scaled_deviatoric_stress;
  r.scaled_path_deviatoric_stress =
      (path_component(probed.stress) - path_component(reference.stress)) /
      reference.stiffness_scale;
  r.isotropic_fabric = probed.isotropic_fabric - reference.isotropic_fabric;
  r.deviatoric_fabric = probed.deviatoric_fabric - reference.deviatoric_fabric;
  r.corrected_coordination_number = probed.coordination.corrected_coordination_number -
                                    reference.coordination.corrected_coordination_number;
  r.reduced_coordination_number = probed.coordination.reduced_coordination_number -
                                  reference.coordination.reduced_coordination_number;
  r.contact_pairs = probed.contact_pairs - reference.contact_pairs;
  r.contacts_opened = pairs_missing(reference_contacts, probed_contacts);
  r.contacts_closed = pairs_missing(probed_contacts, reference_contacts);
  return r;
}

SeriesRecorder probe_path_recorder() {
  return SeriesRecorder(
      {column::probe_strain, column::half, column::applied_strain, column::relaxed});
}

StrainProbe::StrainProbe(const PackingState& state, const Scene& scene, const ProbeOptions& options)
    : scene_(scene), options_(options), reference_(state) {
  if (options.strain_rate && !(*options.strain_rate > 0 && std::isfinite(*options.strain_rate))) {
    std::ostringstream message;
    message << "probe: --rate " << *options.strain_rate << " must be a positive strain rate [1/s]";
    throw Error(message.str());
  }
  if (options.probe_steps < 1 || options.path_interval < 0) {
    std::ostringstream message;
    message << "probe: --probe-steps " << options.probe_steps
            << " must be at least 1 (and the path interval " << options.path_interval
            << " not negative)";
    throw Error(message.str());
  }
  // A relaxation that ends on the criterion leaves a state that the next simulation, built
  // from it, may judge by a hair differently (forces summed in another particle order): relax
  // until a fresh simulation takes no step, so the reference is a fixed point of the probe's
  // own relaxation. One extra pass is the rule; a few allow for round-off.
  constexpr int kMaxPasses = 4;
  for (int pass = 0;; ++pass) {
    Simulation simulation(reference_, scene_, options_.simulation);
    const RelaxResult result = relax(simulation, options_.relax_method, options_.relax_criteria);
    reference_relaxation_.steps += result.steps;
    reference_relaxation_.stopped_by = result.stopped_by;
    reference_relaxation_.ratios = result.ratios;
    if (result.stopped_by == RelaxStop::step_limit) {
      std::ostringstream message;
      message << "probe: the reference state does not relax: step limit ("
              << options_.relax_criteria.max_steps
              << ") reached with E_kin/E_el = " << result.ratios.kinetic_ratio
              << " and max|f|/<f> = " << result.ratios.force_ratio
              << " (raise --max-relax-steps or loosen the tolerances)";
      throw Error(message.str());
    }
    reference_ = simulation.state();
    if (result.steps == 0 || pass + 1 == kMaxPasses) {
      reference_contacts_ = simulation.contacts();
      reference_measurement_ = measure(reference_, reference_contacts_, scene_);
      break;
    }
  }
}

ProbeStage StrainProbe::stage(Simulation& simulation, ProbeMode mode, double increment,
                              double probe_strain, double rate, int half,
                              SeriesRecorder* path) const {
  const Vec3 reference_strain = reference_.box.strain;
  const auto record = [&](const Simulation& s, double relaxed) {
    const double applied = applied_strain_of(mode, s.box().strain - reference_strain);
    path->record(s, {probe_strain, static_cast<double>(half), applied, relaxed});
  };
  const auto report = [&](const Simulation& s) {
    if (options_.progress) options_.progress(s);
  };
  ProbeStage result;
  if (increment != 0) {
    const Vec3 direction = probe_direction(mode);
    const Vec3 axis_rate = (increment > 0 ? rate : -rate) * direction;
    // The y axis moves in both modes; the engine ends the segment on its strain exactly.
    simulation.set_strain_path(StrainPath().then_until(axis_rate, 1, increment * direction[1]));
    result.strain_steps = simulation.path_steps_left();
    if (path) {
      record(simulation, 0.0);
      const std::int64_t every = options_.path_interval > 0
                                     ? options_.path_interval
                                     : std::max<std::int64_t>(1, options_.probe_steps / 50);
      simulation.set_observer(every, [&](const Simulation& s) {
        record(s, 0.0);
        report(s);
      });
    } else if (options_.progress) {
      simulation.set_observer(kProbeProgressInterval, report);
    }
    simulation.advance_path();
    simulation.set_observer(0, {});
  }
  // The force criterion max|f|/<f> is relative to the whole contact force, but a probe of
  // amplitude a changes the forces by ~ a <r>/<delta> ~ 100 a of it: at a = 1e-9 the default
  // 1e-9 left 1 % of the perturbation unrelaxed and Goct off by 0.5 % (docs/hard_cases.md).
  // So the tolerance follows the probe: at most 1e-3 a (unchanged for a >= 1e-6).
  RelaxCriteria criteria = options_.relax_criteria;
  if (probe_strain != 0)
    criteria.force_ratio = std::min(criteria.force_ratio, 1e-3 * std::abs(probe_strain));
  if (options_.progress) simulation.set_observer(kProbeProgressInterval, report);
  result.relaxation = relax(simulation, options_.relax_method, criteria);
  simulation.set_observer(0, {});
  const ContactList contacts = simulation.contacts();
  result.measurement = measure(simulation.state(), contacts, scene_);
  result.response =
      probe_response(reference_measurement_, reference_contacts_, result.measurement, contacts);
  if (path) record(simulation, 1.0);
  return result;
}

ProbeResult StrainProbe::run(ProbeMode mode, double applied_strain, bool unload,
                             SeriesRecorder* path) const {
  if (!std::isfinite(applied_strain)) {
    std::ostringstream message;
    message << "probe: applied strain " << applied_strain << " is not finite";
    throw Error(message.str());
  }
  Simulation simulation(reference_, scene_, options_.simulation);
  ProbeResult result;
  result.mode = mode;
  result.applied_strain = applied_strain;
  result.strain_rate = options_.strain_rate.value_or(
      std::abs(applied_strain) /
      (static_cast<double>(options_.probe_steps) * simulation.time_step()));
  result.loading =
      stage(simulation, mode, applied_strain, applied_strain, result.strain_rate, 0, path);
  if (unload) {
    // Back to the reference box exactly: the increment is what the box has, not -a (the two
    // differ by the round-off of the closed-form strain).
    const double back = -applied_strain_of(mode, simulation.box().strain - reference_.box.strain);
    result.unloading = stage(simulation, mode, back, applied_strain, result.strain_rate, 1, path);
  }
  return result;
}

ProbeResult StrainProbe::probe(ProbeMode mode, double applied_strain, SeriesRecorder* path) const {
  return run(mode, applied_strain, false, path);
}

ProbeResult StrainProbe::load_unload(ProbeMode mode, double applied_strain,
                                     SeriesRecorder* path) const {
  return run(mode, applied_strain, true, path);
}

// Eq. (eqnarray:moduli)
ElasticModuli moduli_from_responses(const ProbeResponse& isotropic, double isotropic_strain,
                                    const ProbeResponse& deviatoric, double deviatoric_strain,
                                    DeviatoricReading reading) {
  if (!(std::isfinite(isotropic_strain) && std::isfinite(deviatoric_strain) &&
        isotropic_strain != 0 && deviatoric_strain != 0)) {
    std::ostringstream message;
    message << "moduli: the probe strains (3 delta eps_v = " << isotropic_strain
            << ", delta eps_dev = " << deviatoric_strain << ") must be finite and non-zero";
    throw Error(message.str());
  }
  ElasticModuli m;
  m.bulk_modulus = isotropic.scaled_pressure / isotropic_strain;
  m.first_anisotropy_modulus = deviatoric.scaled_pressure / deviatoric_strain;
  const auto deviatoric_response = [reading](const ProbeResponse& r) {
    return reading == DeviatoricReading::path ? r.scaled_path_deviatoric_stress
                                              : r.scaled_deviatoric_stress;
  };
  m.second_anisotropy_modulus = deviatoric_response(isotropic) / isotropic_strain;
  m.octahedral_shear_modulus = deviatoric_response(deviatoric) / deviatoric_strain;
  return m;
}

bool ProbeModuli::contacts_changed() const {
  return std::any_of(probes.begin(), probes.end(),
                     [](const ProbeResult& p) { return p.loading.response.contacts_changed(); });
}

ProbeModuli probe_moduli(const StrainProbe& probe, double amplitude) {
  if (!(amplitude > 0 && std::isfinite(amplitude))) {
    std::ostringstream message;
    message << "probe: --amplitude " << amplitude << " must be a positive strain";
    throw Error(message.str());
  }
  // Below jamming no particle carries load: every delta P*, delta sigma*_dev is zero and the
  // moduli are not "zero" but undefined (the linear response finds no rigid network either).
  const Coordination network = coordination(
      contacts_per_particle(probe.reference().particles.size(), probe.reference_contacts()));
  if (network.non_rattlers == 0) {
    std::ostringstream message;
    message << "moduli: the relaxed state is not jammed (" << probe.reference_contacts().size()
            << " contacts, all " << probe.reference().particles.size()
            << " particles rattlers with fewer than 4 contacts, P* = 0): B, A_1, A_2, Goct "
               "are undefined; expected a state above jamming (compress it further)";
    throw Error(message.str());
  }
  ProbeModuli m;
  m.amplitude = amplitude;
  m.probes = {probe.probe(ProbeMode::isotropic, amplitude),
              probe.probe(ProbeMode::isotropic, -amplitude),
              probe.probe(ProbeMode::deviatoric, amplitude),
              probe.probe(ProbeMode::deviatoric, -amplitude)};
  const auto central = [&](DeviatoricReading reading, ElasticModuli* plus, ElasticModuli* minus) {
    const ElasticModuli p = moduli_from_responses(m.probes[0].loading.response, amplitude,
                                                  m.probes[2].loading.response, amplitude, reading);
    const ElasticModuli q =
        moduli_from_responses(m.probes[1].loading.response, -amplitude,
                              m.probes[3].loading.response, -amplitude, reading);
    if (plus) *plus = p;
    if (minus) *minus = q;
    return ElasticModuli{0.5 * (p.bulk_modulus + q.bulk_modulus),
                         0.5 * (p.first_anisotropy_modulus + q.first_anisotropy_modulus),
                         0.5 * (p.second_anisotropy_modulus + q.second_anisotropy_modulus),
                         0.5 * (p.octahedral_shear_modulus + q.octahedral_shear_modulus)};
  };
  m.central = central(DeviatoricReading::path, &m.plus, &m.minus);
  m.magnitude_central = central(DeviatoricReading::magnitude, nullptr, nullptr);
  return m;
}

}  // namespace anisogran
