// Body effect: the paper's background dissipation f_b = -gamma_b v (section 2), scene key
// background_damping: gamma_b in kg/s.
#pragma once

#include <memory>
#include <string>

#include "scene/body_effect.hpp"

namespace YAML {
class Node;
}

namespace anisogran {

class SceneReader;

class BackgroundDamping final : public BodyEffect {
 public:
  static constexpr const char* kName = "background_damping";
  static constexpr const char* kExample = "0.1";

  // Throws Error unless gamma_b >= 0 and finite.
  explicit BackgroundDamping(double coefficient);
  // The effect of the scene's value; errors name the key.
  static std::shared_ptr<const BodyEffect> parse(const SceneReader& reader, const YAML::Node& value,
                                                 const std::string& key);

  const double coefficient;  // gamma_b, kg/s

  const char* name() const final { return kName; }
  bool drives() const final { return false; }
  // A spin decays at the rate of a velocity, exp(-gamma_b t / m): the torque is
  // -gamma_b (I/m) w = -(2/5) gamma_b r^2 w, so that a rattler's spin does not outlive every
  // relaxation.
  double spin_drag() const final { return 0.4 * coefficient; }
  std::string lammps_commands() const final;

  // f_b = -gamma_b v, with v the PECULIAR velocity: the background medium streams with the
  // affine deformation of the box, so a particle moving with the box feels no drag and the
  // damping adds no stress to the imposed deformation.
  void add_force(double /*mass*/, const double* velocity, double* force) const {
    for (int a = 0; a < 3; ++a) force[a] -= coefficient * velocity[a];
  }
};

}  // namespace anisogran
