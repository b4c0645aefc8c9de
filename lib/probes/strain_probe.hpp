// DEM strain probes of a relaxed packing (section 4 of the paper, "Numerical probes" and "How
// small is small?"): a pure isotropic or pure deviatoric strain increment is applied to the box
// at a slow rate, the packing is relaxed again, and the change of stress, fabric and contacts
// relative to the relaxed reference is the response. The moduli of Eq. (eqnarray:moduli) are
// ratios of these responses to the applied strain.
//
// Probes (compression positive, docs/architecture.md), for an applied strain a of either sign:
//   isotropic    3 delta eps_v = a: every axis is compressed by a/3;
//   deviatoric   delta eps_dev = a along H0 = diag(-1, +1, 0): eps_yy = a/sqrt(2) = -eps_xx,
//                eps_zz = 0 (volume conserving), the direction of the shear path.
// The reference is the input state relaxed again with the probes' own criteria, so that the
// reference and every probed state are relaxed to the same tolerance: the residual stress error
// of the relaxation is then common to both and cancels in the difference to first order.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/state.hpp"
#include "engine/relax.hpp"
#include "engine/simulation.hpp"
#include "measures/measure.hpp"
#include "probes/linear_response.hpp"
#include "protocols/recorder.hpp"
#include "scene/scene.hpp"

namespace anisogran {

enum class ProbeMode { isotropic, deviatoric };
// "isotropic" or "deviatoric"; throws Error naming the accepted words.
ProbeMode parse_probe_mode(const std::string& word);
std::string to_string(ProbeMode mode);

// True strain per axis (compression positive) of a probe of unit applied strain:
// isotropic (1, 1, 1)/3, deviatoric (-1, +1, 0)/sqrt(2).
Vec3 probe_direction(ProbeMode mode);

// The probes' default equilibrium criterion, much tighter than a plain relaxation's: a probe
// of amplitude a changes the contact forces by about a B / P* of themselves (2e-5 for a = 1e-6
// at nu = 0.70), so a residual force ratio of 1e-4 would be larger than the response and the
// relaxation after the probe would stop at once. With max|f|/<f> < 1e-9 the DEM moduli agree
// with linear response to about 1e-5 of B at a = 1e-6 (docs/probes.md). FIRE reaches it in a
// few hundred steps at N = 200-1000, 150-400 times fewer than damped dynamics.
RelaxCriteria probe_relax_criteria();

struct ProbeOptions {
  RelaxMethod relax_method = RelaxMethod::fire;
  RelaxCriteria relax_criteria = probe_relax_criteria();
  // Rate of the applied strain, d(3 eps_v)/dt or d(eps_dev)/dt, 1/s. Absent: the strain is
  // applied over probe_steps time steps, i.e. at the rate |a| / (probe_steps dt).
  std::optional<double> strain_rate;
  std::int64_t probe_steps = 1000;
  // Steps between rows of the path series (when a recorder is given); 0: probe_steps / 50.
  std::int64_t path_interval = 0;
  SimulationOptions simulation;
  // Called every kProbeProgressInterval steps of a probe (the strain and the relaxations after
  // it) with its simulation, for a progress report; empty: nothing is called.
  std::function<void(const Simulation&)> progress;
};
inline constexpr std::int64_t kProbeProgressInterval = 1000;

// Change of the state's measures, probed minus reference, both relaxed.
struct ProbeResponse {
  double scaled_pressure = 0;                // delta P*
  double scaled_deviatoric_stress = 0;       // delta sigma*_dev (Eq. (devQ) magnitude)
  double scaled_path_deviatoric_stress = 0;  // delta of dev(sigma*):H0/|H0| (measures/invariants)
  double isotropic_fabric = 0;               // delta F_v
  double deviatoric_fabric = 0;              // delta F_dev
  double corrected_coordination_number = 0;  // delta C*
  double reduced_coordination_number = 0;    // delta C*_p
  std::int64_t contact_pairs = 0;            // delta N_c
  // Pairs touching in the reference and not after the probe, and the reverse. The first probe
  // amplitude with a non-zero count is the paper's elastic limit ("the first change in the
  // number of contacts"); counting the pairs themselves also catches an opening and a closing
  // that leave the number unchanged.
  std::int64_t contacts_opened = 0;
  std::int64_t contacts_closed = 0;
  bool contacts_changed() const { return contacts_opened + contacts_closed > 0; }
};

// The response between two relaxed states and their contact lists (sorted by (i, j), as the
// engine gives them). Throws Error if a list is not sorted.
ProbeResponse probe_response(const Measurement& reference, const ContactList& reference_contacts,
                             const Measurement& probed, const ContactList& probed_contacts);

// One half of a probe: a strain increment applied to the box, then relaxation.
struct ProbeStage {
  std::int64_t strain_steps = 0;  // steps over which the strain was applied
  RelaxResult relaxation;
  Measurement measurement;  // of the relaxed state
  ProbeResponse response;   // relative to the reference
};

struct ProbeResult {
  ProbeMode mode = ProbeMode::isotropic;
  double applied_strain = 0;  // a, signed: 3 delta eps_v or delta eps_dev
  double strain_rate = 0;     // |d a / dt|, 1/s
  ProbeStage loading;         // +a applied and relaxed
  // load_unload only: -a applied from the loaded, relaxed state (back to the reference box)
  // and relaxed; its response is the residual change, zero for an elastic probe.
  std::optional<ProbeStage> unloading;
};

// Columns (after measure's) of the path series: the probe's signed applied strain, the half
// (0 loading, 1 unloading), the applied strain reached along the path relative to the
// reference, and 1 on the rows taken after a relaxation.
SeriesRecorder probe_path_recorder();

class StrainProbe {
 public:
  // Relaxes `state` with the options' criteria, repeating until a fresh simulation of the
  // result needs no step (so that a probe of zero strain is exactly zero). Throws Error if the
  // reference reaches the step limit, or on invalid options.
  StrainProbe(const PackingState& state, const Scene& scene, const ProbeOptions& options = {});

  const PackingState& reference() const { return reference_; }
  const ContactList& reference_contacts() const { return reference_contacts_; }
  const Measurement& reference_measurement() const { return reference_measurement_; }
  const RelaxResult& reference_relaxation() const { return reference_relaxation_; }
  const Scene& scene() const { return scene_; }
  const ProbeOptions& options() const { return options_; }

  // Applies `applied_strain` (signed; zero: nothing is applied and, as the reference already
  // meets the criteria, the response is exactly zero) and relaxes. `path`, when given, receives
  // rows along the way (columns of probe_path_recorder). Throws Error on a non-finite strain.
  ProbeResult probe(ProbeMode mode, double applied_strain, SeriesRecorder* path = nullptr) const;
  // probe(), then the opposite strain back to the reference box, relaxed and measured again.
  ProbeResult load_unload(ProbeMode mode, double applied_strain,
                          SeriesRecorder* path = nullptr) const;

 private:
  ProbeResult run(ProbeMode mode, double applied_strain, bool unload, SeriesRecorder* path) const;
  ProbeStage stage(Simulation& simulation, ProbeMode mode, double increment, double probe_strain,
                   double rate, int half, SeriesRecorder* path) const;

  Scene scene_;
  ProbeOptions options_;
  PackingState reference_;
  ContactList reference_contacts_;
  Measurement reference_measurement_;
  RelaxResult reference_relaxation_;
};

// Eq. (eqnarray:moduli) from one isotropic probe (3 delta eps_v = isotropic_strain) and one
// deviatoric probe (delta eps_dev = deviatoric_strain), both non-zero:
//   B = delta P* / (3 delta eps_v), A1 = delta P* / delta eps_dev,
//   A2 = delta sigma*_dev / (3 delta eps_v), G^oct = delta sigma*_dev / delta eps_dev.
// Which deviatoric stress response A2 and G^oct divide.
enum class DeviatoricReading { path, magnitude };

ElasticModuli moduli_from_responses(const ProbeResponse& isotropic, double isotropic_strain,
                                    const ProbeResponse& deviatoric, double deviatoric_strain,
                                    DeviatoricReading reading = DeviatoricReading::path);

struct ProbeModuli {
  double amplitude = 0;
  // Per sign: probes of +amplitude and of -amplitude; central: their mean, i.e. the central
  // difference (response(+a) - response(-a)) / (2a), whose error is O(a^2) instead of O(a).
  // A2 and G^oct from the path component of delta sigma* (DeviatoricReading::path) ...
  ElasticModuli plus, minus, central;
  // ... and, beside them, from the change of the Eq. (devQ) magnitude, the paper's literal
  // definition, which is ill-conditioned at a nearly isotropic state (docs/paper_notes.md).
  ElasticModuli magnitude_central;
  // isotropic +a, isotropic -a, deviatoric +a, deviatoric -a
  std::array<ProbeResult, 4> probes;
  bool contacts_changed() const;  // in any of the four
};

// The four probes of amplitude > 0 from the same reference. Throws Error otherwise.
ProbeModuli probe_moduli(const StrainProbe& probe, double amplitude);

}  // namespace anisogran
