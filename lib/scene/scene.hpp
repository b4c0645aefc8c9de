// A scene: the physics a run simulates (section 2 of the paper), read from YAML.
// Only the effects a scene lists are compiled into its force loop (engine/).
#pragma once

#include <optional>
#include <string>

#include "core/types.hpp"

namespace anisogran {

// Eq. (contactmodel): f^n = k delta + gamma d(delta)/dt, the paper's linear spring-dashpot.
struct LinearSpringDashpot {
  double stiffness = 1e8;  // k, kg/s^2
  double damping = 1.0;    // gamma, kg/s
};

struct Scene {
  std::string name;
  LinearSpringDashpot normal;                // the only normal law for now
  std::optional<double> background_damping;  // gamma_b, kg/s: f_b = -gamma_b v (absent: off)
  std::optional<Vec3> gravity;               // m/s^2 (absent: off; the paper has none)
  double time_step_fraction = 1.0 / 50.0;    // dt = fraction * t_c of the smallest pair
  std::string yaml;                          // verbatim source, stored in every state
};

// Parses scene YAML; source names the file in error messages. Unknown keys,
// missing parameters and non-physical values are errors.
Scene parse_scene(const std::string& yaml_text, const std::string& source);
Scene load_scene(const std::string& path);

// Time scales of one contact (paper section 2, after Eq. (contactmodel)).
// Reduced mass of a pair, kg: m' = m1 m2 / (m1 + m2) (m/2 for equal masses).
double reduced_mass(double mass_1, double mass_2);
// Contact duration, s: t_c = pi / sqrt(k/m' - (gamma/(2 m'))^2). Throws Error
// for an overdamped pair (k/m' <= (gamma/(2 m'))^2), which never rebounds.
double contact_duration(const LinearSpringDashpot& law, double reduced_mass);
// Restitution coefficient e = exp(-gamma t_c / (2 m')).
double restitution_coefficient(const LinearSpringDashpot& law, double reduced_mass);
// Integration time step, s: time_step_fraction * t_c of the fastest pair, two
// particles of the smallest mass (m' = m_small / 2).
double time_step(const Scene& scene, double smallest_particle_mass);

}  // namespace anisogran
