// Pair effect: the paper's normal contact law, Eq. (contactmodel).
#pragma once

#include "scene/scene.hpp"

namespace anisogran::effects {

struct LinearSpringDashpotForce {
  static constexpr const char* name = "linear_spring_dashpot";

  double stiffness;  // k, kg/s^2
  double damping;    // gamma, kg/s

  explicit LinearSpringDashpotForce(const Scene& scene)
      : stiffness(scene.normal.stiffness), damping(scene.normal.damping) {}

  // Eq. (contactmodel): f^n = k delta + gamma d(delta)/dt, N, positive repulsive.
  // overlap delta = r_i + r_j - |l| > 0 (m); overlap_rate d(delta)/dt (m/s) from the full
  // relative velocity (peculiar + affine streaming of the deforming box, see
  // engine/simulation.hpp). The tensile dashpot force near separation is NOT clipped: the paper's
  // restitution coefficient e = exp(-gamma t_c / (2 m')) is the solution of this unclipped law.
  double normal_force(double overlap, double overlap_rate) const {
    return stiffness * overlap + damping * overlap_rate;
  }
};

}  // namespace anisogran::effects
