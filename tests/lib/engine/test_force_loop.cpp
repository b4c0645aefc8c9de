// The force loop holds exactly the scene's effects; each effect against its closed form; and the
// contact query of a state against brute force.
#include <gtest/gtest.h>

#include <cmath>

#include "brute_force.hpp"
#include "engine/contacts.hpp"
#include "engine/force_loop.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "support/linear_law.hpp"

namespace anisogran::testing {
namespace {

TEST(ForceLoop, AssembledFromTheListedEffectsOnly) {
  Scene scene = paper_scene(true, false);
  EXPECT_EQ(make_force_loop(scene)->description(), "linear_spring_dashpot");
  scene.set_effect(std::make_shared<BackgroundDamping>(0.1));
  EXPECT_EQ(make_force_loop(scene)->description(), "linear_spring_dashpot + background_damping");
  scene.set_effect(std::make_shared<Gravity>(Vec3(0, 0, -9.81)));
  EXPECT_EQ(make_force_loop(scene)->description(),
            "linear_spring_dashpot + background_damping + gravity");
  scene.remove_effect(BackgroundDamping::kName);
  EXPECT_EQ(make_force_loop(scene)->description(), "linear_spring_dashpot + gravity");
}

TEST(ForceLoop, GravityGivesUniformAccelerationExactly) {
  PackingState state;
  state.box.lengths = Vec3::Constant(20e-3);
  add_particle(state, 1e-3, Vec3(10e-3, 10e-3, 10e-3), Vec3(0.01, 0, 0));
  Scene scene = paper_scene(true, false);
  const Vec3 g(0.0, 0.0, -9.81);
  scene.set_effect(std::make_shared<Gravity>(g));
  Simulation simulation(state, scene);
  simulation.advance(1000);
  const double t = simulation.time();
  const PackingState now = simulation.state();
  const Vec3 expected =
      state.particles.position[0] + state.particles.velocity[0] * t + 0.5 * g * t * t;
  EXPECT_LT((now.particles.position[0] - expected).norm(), 1e-15);
  EXPECT_LT((now.particles.velocity[0] - (state.particles.velocity[0] + g * t)).norm(), 1e-14);
}

TEST(ForceLoop, ContactsOfAStateMatchBruteForceWithTheContactLaw) {
  PackingState state = random_packing(300, 3.0, 0.3, 51, /*separated=*/false);
  randomise_velocities(state, 0.5, 52);
  const Scene scene = paper_scene();
  const ContactList contacts = find_contacts(state, scene);
  const auto expected = brute_force_overlaps(state);
  ASSERT_EQ(contacts.size(), expected.size());
  ASSERT_GT(contacts.size(), 100u);
  const auto& p = state.particles;
  for (const Contact& c : contacts) {
    const std::size_t i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    ASSERT_LT(c.i, c.j);
    const Vec3 l = state.box.minimum_image(p.position[i] - p.position[j]);
    EXPECT_LT((c.branch - l).norm(), 1e-15);
    EXPECT_NEAR(c.overlap, expected.at({c.i, c.j}), 1e-15);
    // Eq. (contactmodel) with d(delta)/dt = -(v_i - v_j) . n in a held box.
    const double overlap_rate = -(p.velocity[i] - p.velocity[j]).dot(l.normalized());
    const double f =
        linear_law(scene).stiffness * c.overlap + linear_law(scene).damping * overlap_rate;
    EXPECT_NEAR(c.normal_force, f, 1e-9 * std::fabs(f));
  }
}

TEST(ForceLoop, DashpotSeesTheAffineStreamingVelocity) {
  // Two touching spheres at rest in a box compressed along x: the overlap grows at
  // rate_x |l_x|, so the dashpot adds gamma rate_x |l| to the spring force.
  PackingState state;
  state.box.lengths = Vec3::Constant(20e-3);
  add_particle(state, 1e-3, Vec3(9.0e-3, 10e-3, 10e-3));
  add_particle(state, 1e-3, Vec3(10.99e-3, 10e-3, 10e-3));
  const Scene scene = paper_scene(true, false);
  Simulation simulation(state, scene);
  const double rate = 100.0;  // 1/s
  simulation.set_strain_path(StrainPath().then(Vec3(rate, 0, 0), 1.0));
  const ContactList contacts = simulation.contacts();
  ASSERT_EQ(contacts.size(), 1u);
  const double l = 1.99e-3;
  EXPECT_NEAR(contacts[0].normal_force,
              linear_law(scene).stiffness * (2e-3 - l) + linear_law(scene).damping * rate * l,
              1e-9);
}

}  // namespace
}  // namespace anisogran::testing
