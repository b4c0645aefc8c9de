// A scene: the physics a run simulates (section 2 of the paper), read from YAML.
// Only the effects a scene lists are compiled into its force loop (engine/).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/types.hpp"
#include "scene/law_table.hpp"

namespace anisogran {

struct Scene {
  std::string name;
  // The normal contact law the scene names (contact.normal.law); by default the paper's.
  std::shared_ptr<const NormalLaw> normal = std::make_shared<LinearSpringDashpot>(1e8, 1.0);
  // The tangential law (contact.tangential.law); absent: frictionless (the paper's scene), and the
  // engine then has no angular velocities, torques or contact history at all.
  std::shared_ptr<const TangentialLaw> tangential;
  std::optional<double> background_damping;  // gamma_b, kg/s: f_b = -gamma_b v (absent: off)
  std::optional<Vec3> gravity;               // m/s^2 (absent: off; the paper has none)
  double time_step_fraction = 1.0 / 50.0;    // dt = fraction * t_c of the smallest pair
  std::string yaml;                          // verbatim source, stored in every state
};

// Parses scene YAML; source names the file in error messages. Unknown keys,
// missing parameters and non-physical values are errors. The contact laws are those of `laws`.
Scene parse_scene(const std::string& yaml_text, const std::string& source,
                  const LawTable& laws = registered_laws());
Scene load_scene(const std::string& path);

// Integration time step, s: time_step_fraction * t_c of the fastest pair, two particles of the
// smallest mass (and its radius); with a tangential law, the shorter of its normal t_c and its
// tangential half period. Throws Error if that pair never rebounds or is not physical.
double time_step(const Scene& scene, double smallest_radius, double smallest_mass);

}  // namespace anisogran
