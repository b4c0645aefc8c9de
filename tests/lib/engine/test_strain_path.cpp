// The deforming box: the strain path in closed form, exact volume on an isochoric path after
// 1e6 steps, the affine map of a gas at rest, and exact final strains.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/simulation.hpp"
#include "engine/strain_path.hpp"
#include "engine_fixtures.hpp"

namespace anisogran::testing {
namespace {

TEST(StrainPath, PiecewiseStrainAndRate) {
  const Vec3 rate(1.0, -2.0, 0.5);
  StrainPath path;
  path.then(rate, 2.0).then_until(Vec3(0, 3.0, 0), 1, 0.6).then_reversing(rate, 1.0, 3);
  ASSERT_EQ(path.segments().size(), 5u);
  EXPECT_DOUBLE_EQ(path.duration(), 2.0 + 0.2 + 3.0);
  EXPECT_TRUE(path.strain(0.0).isZero());
  EXPECT_TRUE(path.strain(1.0).isApprox(rate));
  EXPECT_TRUE(path.strain(2.1).isApprox(2.0 * rate + Vec3(0, 0.3, 0)));
  // rate, -rate, rate legs of 1 s after the first two segments.
  EXPECT_TRUE(path.strain(4.2).isApprox(2.0 * rate + Vec3(0, 0.6, 0)));
  EXPECT_TRUE(path.strain(100.0).isApprox(3.0 * rate + Vec3(0, 0.6, 0)));
  EXPECT_EQ(path.rate(0.5), rate);
  EXPECT_EQ(path.rate(2.1), Vec3(0, 3.0, 0));
  EXPECT_EQ(path.rate(3.7), Vec3(-rate));
  EXPECT_TRUE(path.rate(5.2).isZero());
  EXPECT_THROW(StrainPath().then(rate, 0.0), Error);
  EXPECT_THROW(StrainPath().then_until(Vec3(1, 0, 0), 1, 0.1), Error);
  EXPECT_THROW(StrainPath().then_until(Vec3(1, 0, 0), 0, -0.1), Error);
}

// Particles on a 3 x 3 x 3 lattice, far apart: no contact however the box deforms below.
PackingState lattice_gas() {
  PackingState state;
  state.box.lengths = Vec3::Constant(60e-3);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c)
        add_particle(state, 1e-3, Vec3(10e-3 + 20e-3 * a, 10e-3 + 20e-3 * b, 10e-3 + 20e-3 * c));
  return state;
}

TEST(DeformingBox, IsochoricVolumeExactAfterAMillionSteps) {
  PackingState state = lattice_gas();
  randomise_velocities(state, 0.1, 3);
  Simulation simulation(state, paper_scene());
  const std::int64_t steps = 1000000;
  const double duration = static_cast<double>(steps) * simulation.time_step();
  // Undrained shear to aspect ratio 2: strains -ln(2)/2, +ln(2)/2, 0.
  simulation.set_strain_path(StrainPath::undrained_shear(0.5 * std::log(2.0) / duration, duration));
  const double volume = simulation.box().volume();
  double worst = 0;
  simulation.set_observer(1000, [&](const Simulation& s) {
    worst = std::max(worst, std::fabs(s.box().volume() / volume - 1.0));
  });
  EXPECT_EQ(simulation.path_steps_left(), steps);
  simulation.advance_path();
  EXPECT_EQ(simulation.step(), steps);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(std::fabs(simulation.box().volume() / volume - 1.0), 1e-12);
  EXPECT_NEAR(simulation.box().lengths[0] / simulation.box().lengths[1], 2.0, 1e-12);
}

TEST(DeformingBox, GasAtRestFollowsTheAffineMapExactly) {
  const PackingState state = lattice_gas();
  Simulation simulation(state, paper_scene());  // background damping on: must not act
  const double dt = simulation.time_step();
  StrainPath path;
  path.then(Vec3(2e3, 2e3, 2e3), 3000 * dt)                 // isotropic compression
      .then_reversing(Vec3(-5e3, 5e3, 0.0), 4000 * dt, 3);  // shear, reverse, shear
  simulation.set_strain_path(path);
  simulation.advance_path();
  const PackingState now = simulation.state();
  const Vec3 eps_expected = 3000 * dt * Vec3(2e3, 2e3, 2e3) + 4000 * dt * Vec3(-5e3, 5e3, 0.0);
  EXPECT_TRUE(now.box.strain.isApprox(eps_expected, 1e-13));
  const Vec3 stretch = now.box.lengths.array() / state.box.lengths.array();
  EXPECT_TRUE(stretch.isApprox((-eps_expected.array()).exp().matrix(), 1e-13));
  for (std::size_t i = 0; i < state.particles.size(); ++i) {
    const Vec3 expected = state.particles.position[i].array() * stretch.array();
    EXPECT_LT((now.particles.position[i] - expected).norm(), 1e-12 * now.box.lengths.norm());
    EXPECT_EQ(now.particles.velocity[i], Vec3::Zero());
    EXPECT_EQ(now.particles.id[i], state.particles.id[i]);
  }
  EXPECT_TRUE(simulation.contacts().empty());
}

TEST(DeformingBox, PathEndsExactlyAtItsStrainAndThenHolds) {
  const PackingState state = lattice_gas();
  Simulation simulation(state, paper_scene());
  const double dt = simulation.time_step();
  // A duration that is not a whole number of steps: the last step is shortened in strain.
  simulation.set_strain_path(StrainPath().then_until(Vec3(0, 1e3, 0), 1, 1e-3 + 0.37 * dt * 1e3));
  simulation.advance_path();
  EXPECT_DOUBLE_EQ(simulation.box().strain[1], 1e-3 + 0.37 * dt * 1e3);
  EXPECT_TRUE(simulation.strain_rate().isZero());
  const Vec3 held = simulation.box().lengths;
  simulation.advance(10);
  EXPECT_EQ(simulation.box().lengths, held);
}

}  // namespace
}  // namespace anisogran::testing
