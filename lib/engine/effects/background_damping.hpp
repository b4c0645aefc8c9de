// Body effect: the paper's background dissipation f_b = -gamma_b v_i (section 2).
#pragma once

#include "scene/scene.hpp"

namespace anisogran::effects {

struct BackgroundDamping {
  static constexpr const char* name = "background_damping";
  static bool listed(const Scene& scene) { return scene.background_damping.has_value(); }

  double coefficient;  // gamma_b, kg/s

  explicit BackgroundDamping(const Scene& scene) : coefficient(*scene.background_damping) {}

  // f_b = -gamma_b v, with v the PECULIAR velocity: the background medium streams with the
  // affine deformation of the box, so a particle moving with the box feels no drag and the
  // damping adds no stress to the imposed deformation.
  void add_force(double /*mass*/, const double* velocity, double* force) const {
    for (int a = 0; a < 3; ++a) force[a] -= coefficient * velocity[a];
  }
};

}  // namespace anisogran::effects
