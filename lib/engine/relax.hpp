// Relaxation in a held box until mechanical equilibrium: the states on which the paper measures
// and probes (sections 3-4) are "relaxed", with no criterion stated (docs/paper_notes.md). Ours:
//   kinetic ratio  E_kin / E_el                 < kinetic_ratio, and
//   force ratio    max_i |f_i| / <|f^n|>_c      < force_ratio,
// both checked every check_interval steps, or a step limit.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "engine/checkpoint.hpp"
#include "engine/simulation.hpp"

namespace anisogran {

enum class RelaxMethod {
  damped_dynamics,  // the scene's own dynamics (dashpot and background damping)
  fire,             // FIRE (Bitzek et al., PRL 97, 170201, 2006) on top of the scene's forces
  // The scene's dynamics until E_kin/E_el < switch_kinetic_ratio, then FIRE to the criteria:
  // the dissipative start, where overlaps shrink and sigma*_dev drops (section 4), by the
  // scene's physics; the slow exponential tail of damped dynamics by FIRE (docs/accuracy.md).
  hybrid,
};
// "damped", "fire" or "hybrid"; throws Error naming the accepted words.
RelaxMethod parse_relax_method(const std::string& word);
std::string to_string(RelaxMethod method);

inline constexpr double kMaximumRelaxTimeStepFraction = 0.2;

struct RelaxCriteria {
  double kinetic_ratio = 1e-8;  // E_kin / E_el
  double force_ratio = 1e-4;    // max |f_i| / mean |f^n|
  // Below jamming E_el and the contact forces vanish, and the ratios would never fall. Both
  // denominators are therefore floored at the scale of a barely jammed packing: a contact at
  // overlap delta_ref = reference_overlap * <r> between two spheres of mean radius, i.e.
  // E_el >= N U(delta_ref) and mean |f^n| >= f(delta_ref) of the scene's law (N k delta_ref^2 / 2
  // and k delta_ref for the paper's). Above jamming (delta ~ 1e-2 <r>) the floor never acts.
  double reference_overlap = 1e-3;
  double switch_kinetic_ratio = 1e-4;  // hybrid: damped dynamics down to this E_kin / E_el
  // The damped phase's time step as a fraction of the smallest pair's contact duration; 0: the
  // simulation's own (the scene's). The scene's dynamics at a coarser step: at most
  // kMaximumRelaxTimeStepFraction, FIRE's own bound, below velocity Verlet's stability limit on a
  // dense network. The simulation's step is restored at the end (docs/accuracy.md).
  double time_step_fraction = 0;
  std::int64_t check_interval = 1000;   // steps
  std::int64_t max_steps = 10'000'000;  // give up after this many steps
};

// The two ratios of a state. A packing with no contacts has E_el = 0 and no contact force: a
// ratio is 0 when its numerator is 0 too, infinite otherwise.
struct EquilibriumRatios {
  double kinetic_ratio = 0;
  double force_ratio = 0;
};
// reference_overlap as in RelaxCriteria.
EquilibriumRatios equilibrium_ratios(const Simulation& simulation, double reference_overlap = 1e-3);

enum class RelaxStop { equilibrium, step_limit };

struct RelaxResult {
  RelaxStop stopped_by = RelaxStop::step_limit;
  std::int64_t steps = 0;
  EquilibriumRatios ratios;  // at the stop
};

// Holds the box (any strain path is ended) and runs until the criteria hold or max_steps.
// With checkpoints, a safe point before every chunk of steps (cursor "relax.*"); when the
// cursor already holds "relax.steps", the relaxation continues from a restored checkpoint.
// Hybrid: the damped phase stops at the first check with E_kin/E_el < switch_kinetic_ratio
// (or when the criteria already hold); its steps count in the result's. The damped phase runs at
// time_step_fraction of the smallest contact duration when that is > 0; throws Error when it is
// negative or above kMaximumRelaxTimeStepFraction.
// FIRE uses the standard parameters (N_min = 5, f_inc = 1.1, f_dec = 0.5, alpha_start = 0.1,
// f_alpha = 0.99, dt_max = 10 dt, at most max(dt, 0.2 t_c of the smallest pair)) starting from the
// simulation's time step, which it restores.
RelaxResult relax(Simulation& simulation, RelaxMethod method, const RelaxCriteria& criteria = {},
                  Checkpoints* checkpoints = nullptr);

// One line: "equilibrium after 12000 steps (E_kin/E_el = 3e-9, max|f|/<f> = 8e-5)".
std::string describe(const RelaxResult& result);
// The same as the output's run record (docs/format.md): relax_steps, relax_equilibrium (1 or 0),
// relax_kinetic_ratio, relax_force_ratio.
std::map<std::string, double> relax_run_record(const RelaxResult& result);

}  // namespace anisogran
