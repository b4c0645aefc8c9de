// Periodic, axis-aligned (triaxial) box [0, L_x) x [0, L_y) x [0, L_z).
#pragma once

#include <cmath>

#include "core/types.hpp"

namespace anisogran {

struct PeriodicBox {
  Vec3 lengths = Vec3::Ones();  // m
  Vec3 strain = Vec3::Zero();   // accumulated true strain per axis, compression positive

  double volume() const { return lengths.prod(); }

  // Minimum-image separation vector for a box whose lengths exceed twice the
  // interaction range (checked when a state is read).
  Vec3 minimum_image(Vec3 d) const {
    for (int a = 0; a < 3; ++a) d[a] -= lengths[a] * std::nearbyint(d[a] / lengths[a]);
    return d;
  }

  // Position folded into [0, L).
  Vec3 wrap(Vec3 p) const {
    for (int a = 0; a < 3; ++a) {
      p[a] -= lengths[a] * std::floor(p[a] / lengths[a]);
      if (p[a] < 0.0) p[a] += lengths[a];  // p/L rounded up to an integer
      if (p[a] >= lengths[a]) p[a] = 0.0;  // round-off at the upper face
    }
    return p;
  }
};

}  // namespace anisogran
