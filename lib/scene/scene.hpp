// A scene: the physics a run simulates (section 2 of the paper), read from YAML.
// Only the effects a scene lists are compiled into its force loop (engine/).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "scene/scene_table.hpp"

namespace anisogran {

struct Scene {
  std::string name;
  // The normal contact law the scene names (contact.normal.law); by default the paper's.
  std::shared_ptr<const NormalLaw> normal = std::make_shared<LinearSpringDashpot>(1e8, 1.0);
  // The tangential law (contact.tangential.law); absent: frictionless (the paper's scene), and the
  // engine then has no angular velocities, torques or contact history at all.
  std::shared_ptr<const TangentialLaw> tangential;
  // The body effects the scene lists (scene/effects/: background_damping, f_b = -gamma_b v;
  // gravity), in the registry's order; none listed: none computed.
  std::vector<std::shared_ptr<const BodyEffect>> effects;
  double time_step_fraction = 1.0 / 50.0;  // dt = fraction * t_c of the smallest pair
  std::string yaml;                        // verbatim source, stored in every state

  // The listed effect of class Effect, or nullptr.
  template <class Effect>
  const Effect* effect() const {
    for (const auto& listed : effects)
      if (const auto* found = dynamic_cast<const Effect*>(listed.get())) return found;
    return nullptr;
  }
  // Lists `effect`, replacing one of its name; remove_effect takes one off the list.
  void set_effect(std::shared_ptr<const BodyEffect> effect);
  void remove_effect(const std::string& effect_name);
  // Whether a listed effect drives the particles from outside (BodyEffect::drives).
  bool driven_by_effects() const;
  // The summed spin drag of the listed effects, kg/s (BodyEffect::spin_drag).
  double spin_drag() const;
};

// Parses scene YAML; source names the file in error messages. Unknown keys,
// missing parameters and non-physical values are errors. The contact laws and effects are those
// of `parts`.
Scene parse_scene(const std::string& yaml_text, const std::string& source,
                  const SceneTable& parts = registered_parts());
Scene load_scene(const std::string& path);

// Integration time step, s: time_step_fraction * t_c of the fastest pair, two particles of the
// smallest mass (and its radius); with a tangential law, the shorter of its normal t_c and its
// tangential half period. Throws Error if that pair never rebounds or is not physical.
double time_step(const Scene& scene, double smallest_radius, double smallest_mass);

}  // namespace anisogran
