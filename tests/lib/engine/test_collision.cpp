// Two-particle head-on collisions against the closed-form solution of Eq. (contactmodel):
// contact duration t_c = pi / sqrt(k/m' - (gamma/2m')^2) and restitution e = exp(-gamma t_c/2m'),
// and the values the paper states for the average and the smallest pair.
#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"

namespace anisogran::testing {
namespace {

struct Collision {
  double contact_duration;  // s
  double restitution;       // 1
};

// Two equal spheres approaching head-on along x at relative speed 2 v0 in a held box.
Collision collide(double radius, double steps_per_contact) {
  const Scene scene = paper_scene(/*contact_damping=*/true, /*background=*/false);
  const double m = sphere_mass(radius);
  const double t_c = contact_duration(scene.normal, reduced_mass(m, m));
  PackingState state;
  state.box.lengths = Vec3::Constant(12e-3);
  const double dt = t_c / steps_per_contact;
  const double v0 = 0.1, gap = 10 * v0 * dt;  // m/s; m: contact after about 10 steps
  add_particle(state, radius, Vec3(6e-3 - radius - gap, 6e-3, 6e-3), Vec3(v0, 0, 0));
  add_particle(state, radius, Vec3(6e-3 + radius + gap, 6e-3, 6e-3), Vec3(-v0, 0, 0));
  SimulationOptions options;
  options.time_step = dt;
  Simulation simulation(state, scene, options);

  // Overlap delta(t) = 2r - |l| sampled every step; the contact starts and ends where delta
  // crosses zero (located by linear interpolation between steps).
  auto overlap = [&] {
    const PackingState now = simulation.state();
    const Vec3 l = now.box.minimum_image(now.particles.position[0] - now.particles.position[1]);
    return 2.0 * radius - l.norm();
  };
  double previous = overlap(), start = -1, end = -1;
  while (end < 0) {
    simulation.advance(1);
    const double current = overlap();
    const double crossing = simulation.time() - dt * current / (current - previous);
    if (previous <= 0 && current > 0) start = crossing;
    if (previous > 0 && current <= 0) end = crossing;
    previous = current;
    if (simulation.time() > 100 * t_c) ADD_FAILURE() << "no separation";
    if (simulation.time() > 100 * t_c) break;
  }
  const PackingState after = simulation.state();
  const double v_after = after.particles.velocity[1][0] - after.particles.velocity[0][0];
  return {end - start, v_after / (2.0 * v0)};
}

TEST(Collision, AveragePairMatchesClosedFormAndPaper) {
  const Scene scene = paper_scene();
  const double m = sphere_mass(1e-3);
  EXPECT_NEAR(m, 8.377e-6, 1e-9);
  const double t_c = contact_duration(scene.normal, reduced_mass(m, m));
  const double e = restitution_coefficient(scene.normal, reduced_mass(m, m));
  const Collision measured = collide(1e-3, 500);
  EXPECT_NEAR(measured.contact_duration / t_c, 1.0, 5e-3);
  EXPECT_NEAR(measured.restitution / e, 1.0, 5e-3);
  EXPECT_NEAR(measured.contact_duration / 0.6431e-6, 1.0, 5e-3);
  EXPECT_NEAR(measured.restitution / 0.926, 1.0, 5e-3);
}

TEST(Collision, SmallestPairMatchesClosedFormAndPaper) {
  const Scene scene = paper_scene();
  const double m = sphere_mass(0.5e-3);
  EXPECT_NEAR(m, 1.047e-6, 1e-9);
  const double t_c = contact_duration(scene.normal, reduced_mass(m, m));
  const double e = restitution_coefficient(scene.normal, reduced_mass(m, m));
  const Collision measured = collide(0.5e-3, 500);
  EXPECT_NEAR(measured.contact_duration / t_c, 1.0, 5e-3);
  EXPECT_NEAR(measured.restitution / e, 1.0, 5e-3);
  EXPECT_NEAR(measured.contact_duration / 0.2279e-6, 1.0, 5e-3);
  EXPECT_NEAR(measured.restitution / 0.804, 1.0, 5e-3);
}

TEST(Collision, SceneTimeStepResolvesTheSmallestPairWithinHalfAPercent) {
  // At the scene's own step (t_c,min / 50) the duration is resolved to 0.5 %; the restitution is
  // about 0.75 % high because the dashpot sees the half-step velocity (as in LAMMPS), so it is
  // held to 1 %.
  const Scene scene = paper_scene();
  const double m = sphere_mass(0.5e-3);
  const double t_c = contact_duration(scene.normal, reduced_mass(m, m));
  const Collision measured = collide(0.5e-3, 1.0 / scene.time_step_fraction);
  EXPECT_NEAR(measured.contact_duration / t_c, 1.0, 5e-3);
  EXPECT_NEAR(measured.restitution / restitution_coefficient(scene.normal, reduced_mass(m, m)), 1.0,
              1e-2);
}

}  // namespace
}  // namespace anisogran::testing
