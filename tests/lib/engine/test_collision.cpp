// Two-particle head-on collisions against the closed-form solution of Eq. (contactmodel):
// contact duration t_c = pi / sqrt(k/m' - (gamma/2m')^2) and restitution e = exp(-gamma t_c/2m'),
// and the values the paper states for the average and the smallest pair; and against Hertz's law
// with Tsuji's damping: its e, and its t_c (the classical closed form when elastic).
#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"

namespace anisogran::testing {
namespace {

struct Collision {
  double contact_duration;  // s
  double restitution;       // 1
};

// Relative approach speed of the collisions, m/s.
constexpr double kImpactSpeed = 0.2;

// Two equal spheres approaching head-on along x at relative speed 2 v0 = kImpactSpeed in a held
// box; the step is t_c / steps_per_contact with t_c the law's (at kImpactSpeed).
Collision collide(const Scene& scene, double radius, double steps_per_contact) {
  const double m = sphere_mass(radius);
  const double t_c = scene.normal->contact_duration(ContactPair::equal(radius, m));
  PackingState state;
  state.box.lengths = Vec3::Constant(12e-3);
  const double dt = t_c / steps_per_contact;
  const double v0 = kImpactSpeed / 2, gap = 10 * v0 * dt;  // m/s; m: contact after ~10 steps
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
  const double t_c = scene.normal->contact_duration(ContactPair::equal(1e-3, m));
  const double e = scene.normal->restitution_coefficient(ContactPair::equal(1e-3, m));
  const Collision measured = collide(paper_scene(true, false), 1e-3, 500);
  EXPECT_NEAR(measured.contact_duration / t_c, 1.0, 5e-3);
  EXPECT_NEAR(measured.restitution / e, 1.0, 5e-3);
  EXPECT_NEAR(measured.contact_duration / 0.6431e-6, 1.0, 5e-3);
  EXPECT_NEAR(measured.restitution / 0.926, 1.0, 5e-3);
}

TEST(Collision, SmallestPairMatchesClosedFormAndPaper) {
  const Scene scene = paper_scene();
  const double m = sphere_mass(0.5e-3);
  EXPECT_NEAR(m, 1.047e-6, 1e-9);
  const double t_c = scene.normal->contact_duration(ContactPair::equal(0.5e-3, m));
  const double e = scene.normal->restitution_coefficient(ContactPair::equal(0.5e-3, m));
  const Collision measured = collide(paper_scene(true, false), 0.5e-3, 500);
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
  const double t_c = scene.normal->contact_duration(ContactPair::equal(0.5e-3, m));
  const Collision measured =
      collide(paper_scene(true, false), 0.5e-3, 1.0 / scene.time_step_fraction);
  EXPECT_NEAR(measured.contact_duration / t_c, 1.0, 5e-3);
  EXPECT_NEAR(
      measured.restitution / scene.normal->restitution_coefficient(ContactPair::equal(0.5e-3, m)),
      1.0, 1e-2);
}

// Hertz with Tsuji's damping for two restitution coefficients and without damping, for the
// smallest and the largest pair of the polydisperse range: t_c and e within 0.5 % of the law's at
// 500 steps per contact (measured: t_c within 6e-5, e within 5.5e-4). At the scene's own step
// (t_c / 50) t_c is within 0.1 % and e is high by up to 0.8 % (e = 0.5; 0.13 % for e = 0.9),
// held to 1 % as for the linear law. The law's impact speed is the collisions'.
TEST(Collision, HertzPairsMatchTheLawsDurationAndRestitution) {
  for (const double restitution : {1.0, 0.9, 0.5}) {
    const Scene from_file = hertz_scene(restitution, /*background=*/false);
    const auto& file_law = dynamic_cast<const HertzTsuji&>(*from_file.normal);
    Scene scene = from_file;
    scene.normal = std::make_shared<HertzTsuji>(file_law.youngs_modulus, file_law.poisson_ratio,
                                                restitution, kImpactSpeed);
    for (const double radius : {0.5e-3, 1.5e-3})
      for (const double steps : {500.0, 1.0 / scene.time_step_fraction}) {
        const double m = sphere_mass(radius);
        const ContactPair pair = ContactPair::equal(radius, m);
        const Collision measured = collide(scene, radius, steps);
        const double t_c = scene.normal->contact_duration(pair);
        EXPECT_NEAR(measured.contact_duration / t_c, 1.0, 5e-3)
            << "e " << restitution << " r " << radius << " steps " << steps;
        EXPECT_NEAR(measured.restitution / restitution, 1.0, steps < 500 ? 1e-2 : 5e-3)
            << "e " << restitution << " r " << radius << " steps " << steps;
        RecordProperty("t_c_error_e" + std::to_string(restitution) + "_r" + std::to_string(radius) +
                           "_steps" + std::to_string(steps),
                       std::to_string(measured.contact_duration / t_c - 1.0));
        RecordProperty("e_error_e" + std::to_string(restitution) + "_r" + std::to_string(radius) +
                           "_steps" + std::to_string(steps),
                       std::to_string(measured.restitution / restitution - 1.0));
      }
  }
}

}  // namespace
}  // namespace anisogran::testing
