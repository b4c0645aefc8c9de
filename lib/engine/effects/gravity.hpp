// Body effect: gravity m_i g of Eq. (force); the paper neglects it, a scene may list it.
#pragma once

#include "scene/scene.hpp"

namespace anisogran::effects {

struct Gravity {
  static constexpr const char* name = "gravity";
  static bool listed(const Scene& scene) { return scene.gravity.has_value(); }

  double acceleration[3];  // g, m/s^2

  explicit Gravity(const Scene& scene)
      : acceleration{(*scene.gravity)[0], (*scene.gravity)[1], (*scene.gravity)[2]} {}

  void add_force(double mass, const double* /*velocity*/, double* force) const {
    for (int a = 0; a < 3; ++a) force[a] += mass * acceleration[a];
  }
};

}  // namespace anisogran::effects
