// perturb_velocities: its size, zero net momentum, reproducibility by seed, refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "packing/gas.hpp"
#include "packing/perturbation.hpp"

namespace anisogran {
namespace {

PackingState gas() {
  GasParameters parameters;
  parameters.particle_count = 2000;
  parameters.seed = 4;
  return generate_gas(parameters);
}

double rms_component(const std::vector<Vec3>& velocities) {
  double sum = 0;
  for (const Vec3& v : velocities) sum += v.squaredNorm();
  return std::sqrt(sum / (3.0 * static_cast<double>(velocities.size())));
}

TEST(Perturbation, SizeIsRelativeToTheRmsVelocityAndMomentumIsKept) {
  const PackingState before = gas();
  PackingState after = before;
  const double relative = 1e-3;
  perturb_velocities(after.particles, relative, 7);
  std::vector<Vec3> kick(before.particles.size());
  Vec3 momentum_before = Vec3::Zero(), momentum_after = Vec3::Zero();
  for (std::size_t i = 0; i < kick.size(); ++i) {
    kick[i] = after.particles.velocity[i] - before.particles.velocity[i];
    momentum_before += before.particles.mass[i] * before.particles.velocity[i];
    momentum_after += before.particles.mass[i] * after.particles.velocity[i];
  }
  // 6000 normal components: their rms is 1 within 3 % (the sampling error is 0.9 %; the removed
  // drift changes it by ~1/N).
  EXPECT_NEAR(rms_component(kick) / (relative * rms_component(before.particles.velocity)), 1.0,
              0.03);
  // The net momentum is unchanged to round-off of the sum.
  const double momentum_scale = before.particles.mass[0] *
                                rms_component(before.particles.velocity) *
                                static_cast<double>(kick.size());
  EXPECT_LT((momentum_after - momentum_before).norm(), 1e-12 * momentum_scale);
  EXPECT_TRUE(after.particles.position == before.particles.position);
}

TEST(Perturbation, SameSeedSameKickOtherSeedOtherKickZeroNoChange) {
  const PackingState before = gas();
  PackingState a = before, b = before, c = before, zero = before;
  perturb_velocities(a.particles, 1e-10, 1);
  perturb_velocities(b.particles, 1e-10, 1);
  perturb_velocities(c.particles, 1e-10, 2);
  perturb_velocities(zero.particles, 0.0, 1);
  EXPECT_TRUE(a.particles.velocity == b.particles.velocity);
  EXPECT_FALSE(a.particles.velocity == c.particles.velocity);
  EXPECT_FALSE(a.particles.velocity == before.particles.velocity);
  EXPECT_TRUE(zero.particles.velocity == before.particles.velocity);
}

TEST(Perturbation, RefusesNegativeSizesAndStatesAtRest) {
  PackingState state = gas();
  EXPECT_THROW(perturb_velocities(state.particles, -1e-10, 1), Error);
  EXPECT_THROW(perturb_velocities(state.particles, NAN, 1), Error);
  for (Vec3& v : state.particles.velocity) v.setZero();
  EXPECT_THROW(perturb_velocities(state.particles, 1e-10, 1), Error);
  perturb_velocities(state.particles, 0.0, 1);  // nothing asked, nothing to refuse
}

}  // namespace
}  // namespace anisogran
