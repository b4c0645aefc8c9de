#include "packing/perturbation.hpp"

#include <cmath>
#include <string>

#include "core/types.hpp"
#include "packing/random.hpp"

namespace anisogran {

void perturb_velocities(Particles& particles, double relative, std::uint64_t seed) {
  if (!(relative >= 0) || !std::isfinite(relative))
    throw Error("velocity perturbation " + exact_number(relative) +
                "; expected a finite relative size >= 0");
  if (relative == 0) return;
  const std::size_t n = particles.size();
  double sum_of_squares = 0;
  for (const Vec3& v : particles.velocity) sum_of_squares += v.squaredNorm();
  const double velocity_rms =
      n > 0 ? std::sqrt(sum_of_squares / (3.0 * static_cast<double>(n))) : 0.0;
  if (velocity_rms == 0)
    throw Error(
        "velocity perturbation: every velocity is zero, so a relative perturbation has no "
        "scale");
  RandomStream random(seed);
  std::vector<Vec3> kick(n);
  Vec3 momentum = Vec3::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) kick[i][k] = relative * velocity_rms * random.normal();
    momentum += particles.mass[i] * kick[i];
    mass += particles.mass[i];
  }
  const Vec3 drift = momentum / mass;
  for (std::size_t i = 0; i < n; ++i) particles.velocity[i] += kick[i] - drift;
}

}  // namespace anisogran
