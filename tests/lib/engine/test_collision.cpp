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
// box; the step is t_c / steps_per_contact with t_c the law's (at kImpactSpeed). The contact
// starts `phase` (in [0, 1)) of a step after the 10th step: at phase 0 it starts on a step, and
// with an integer steps_per_contact it also ends on one, the worst case for a dashpot whose force
// jumps (linear law) or grows as delta^(1/4) (Tsuji's) at touch and at separation.
Collision collide(const Scene& scene, double radius, double steps_per_contact, double phase = 0.0) {
  const double m = sphere_mass(radius);
  const double t_c = scene.normal->contact_duration(ContactPair::equal(radius, m));
  PackingState state;
  state.box.lengths = Vec3::Constant(12e-3);
  const double dt = t_c / steps_per_contact;
  const double v0 = kImpactSpeed / 2,
               gap = (10 + phase) * v0 * dt;  // m/s; m: contact after 10 steps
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

// Errors (measured / law's - 1) of t_c and e over collisions whose contact starts at the phases
// (k + 1/2)/16 of a step and at phase 0: what the collisions of a packing, which start anywhere
// within a step, see.
struct PhaseScan {
  double duration_min = 1, duration_max = -1;
  double restitution_min = 1, restitution_max = -1, restitution_mean = 0;
};

PhaseScan scan_phases(const Scene& scene, double radius, double steps_per_contact) {
  const ContactPair pair = ContactPair::equal(radius, sphere_mass(radius));
  const double t_c = scene.normal->contact_duration(pair);
  const double e = scene.normal->restitution_coefficient(pair);
  constexpr int kPhases = 16;
  PhaseScan scan;
  for (int k = -1; k < kPhases; ++k) {
    const Collision c =
        collide(scene, radius, steps_per_contact, k < 0 ? 0.0 : (k + 0.5) / kPhases);
    const double duration = c.contact_duration / t_c - 1, restitution = c.restitution / e - 1;
    scan.duration_min = std::min(scan.duration_min, duration);
    scan.duration_max = std::max(scan.duration_max, duration);
    scan.restitution_min = std::min(scan.restitution_min, restitution);
    scan.restitution_max = std::max(scan.restitution_max, restitution);
    scan.restitution_mean += restitution / (kPhases + 1);
  }
  return scan;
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
  // At the scene's own step (t_c,min / 50) the duration is resolved to 0.5 % for every phase of
  // the contact's start within a step. The restitution of a collision that starts and ends on a
  // step (phase 0, steps per contact an integer) is 0.83 % high, since the dashpot force jumps to
  // gamma d(delta)/dt at touch and from it at separation, which the trapezoidal kicks of velocity
  // Verlet see only at the step points; at every other phase it is -0.05 %: so e is held to 1 %
  // for every phase and to 0.5 % on average over the phases.
  const Scene scene = paper_scene();
  const double m = sphere_mass(0.5e-3);
  const double t_c = scene.normal->contact_duration(ContactPair::equal(0.5e-3, m));
  const Collision measured =
      collide(paper_scene(true, false), 0.5e-3, 1.0 / scene.time_step_fraction);
  EXPECT_NEAR(measured.contact_duration / t_c, 1.0, 5e-3);
  EXPECT_NEAR(
      measured.restitution / scene.normal->restitution_coefficient(ContactPair::equal(0.5e-3, m)),
      1.0, 1e-2);
  const PhaseScan scan =
      scan_phases(paper_scene(true, false), 0.5e-3, 1.0 / scene.time_step_fraction);
  EXPECT_LT(std::max(-scan.duration_min, scan.duration_max), 5e-3);
  EXPECT_LT(std::max(-scan.restitution_min, scan.restitution_max), 1e-2);
  EXPECT_LT(std::abs(scan.restitution_mean), 5e-3);
  RecordProperty("e_error_mean", std::to_string(scan.restitution_mean));
}

// The Hertz scene with restitution e, its impact speed the collisions' (kImpactSpeed).
Scene hertz_collision_scene(double restitution) {
  const Scene from_file = hertz_scene(restitution, /*background=*/false);
  const auto& file_law = dynamic_cast<const HertzTsuji&>(*from_file.normal);
  Scene scene = from_file;
  scene.normal = std::make_shared<HertzTsuji>(file_law.youngs_modulus, file_law.poisson_ratio,
                                              restitution, kImpactSpeed);
  return scene;
}

// Hertz with Tsuji's damping for two restitution coefficients and without damping, for the
// smallest and the largest pair of the polydisperse range, the contact starting on a step (the
// worst phase): t_c and e within 0.5 % of the law's at 500 steps per contact (measured: t_c
// within 6e-5, e within 5.5e-4). The law's t_c and e are exact (alpha(e) from the integrated
// collision, tested in tests/lib/scene/test_hertz.cpp): what remains is velocity Verlet's error.
TEST(Collision, HertzPairsMatchTheLawsDurationAndRestitution) {
  for (const double restitution : {1.0, 0.9, 0.5}) {
    const Scene scene = hertz_collision_scene(restitution);
    for (const double radius : {0.5e-3, 1.5e-3}) {
      const ContactPair pair = ContactPair::equal(radius, sphere_mass(radius));
      const Collision measured = collide(scene, radius, 500);
      EXPECT_NEAR(measured.contact_duration / scene.normal->contact_duration(pair), 1.0, 5e-3)
          << "e " << restitution << " r " << radius;
      EXPECT_NEAR(measured.restitution / restitution, 1.0, 5e-3)
          << "e " << restitution << " r " << radius;
    }
  }
}

// At the scene's own step (t_c / 50), over the phases of the contact's start within a step: t_c
// within 0.5 % at every phase (measured: within 0.09 %) and e within 0.5 % on average (measured:
// -0.013 % for e = 0.9, -0.05 % for e = 0.5) and at every phase for the scene's e = 0.9 (-0.05 %
// to +0.13 %). For e = 0.5 the worst phase, contact starting and ending on a step, is 0.82 % high
// (the range is -0.30 % to +0.82 %), held to 1 % as for the linear law: Tsuji's dashpot force
// grows as delta^(1/4) from touch and falls so to separation, and the trapezoidal kicks of
// velocity Verlet miss a part of its impulse of order dt^(5/4) (next test). e = 1: within 4e-5.
TEST(Collision, HertzSceneStepResolvesTheDurationAndRestitutionOverPhases) {
  for (const double restitution : {1.0, 0.9, 0.5}) {
    const Scene scene = hertz_collision_scene(restitution);
    for (const double radius : {0.5e-3, 1.5e-3}) {
      const PhaseScan scan = scan_phases(scene, radius, 1.0 / scene.time_step_fraction);
      const std::string what = "e " + std::to_string(restitution) + " r " + std::to_string(radius);
      EXPECT_LT(std::max(-scan.duration_min, scan.duration_max), 5e-3) << what;
      EXPECT_LT(std::abs(scan.restitution_mean), 5e-3) << what;
      EXPECT_LT(std::max(-scan.restitution_min, scan.restitution_max),
                restitution == 0.5 ? 1e-2 : 5e-3)
          << what;
      RecordProperty(
          "e_error_range_e" + std::to_string(restitution) + "_r" + std::to_string(radius),
          std::to_string(scan.restitution_min) + " " + std::to_string(scan.restitution_max));
      RecordProperty(
          "t_c_error_range_e" + std::to_string(restitution) + "_r" + std::to_string(radius),
          std::to_string(scan.duration_min) + " " + std::to_string(scan.duration_max));
      RecordProperty("e_error_mean_e" + std::to_string(restitution) + "_r" + std::to_string(radius),
                     std::to_string(scan.restitution_mean));
    }
  }
}

// The worst phase's error of e shrinks as dt^(5/4), the order of the impulse that trapezoidal
// kicks miss of a force growing as (time since touch)^(1/4): from 50 to 400 steps per contact by
// 8^1.18 (measured, e = 0.9 and 0.5; held to orders 1.1-1.4). At 100 steps per contact
// (fraction 0.01) e = 0.5 is within 0.5 % at every phase (measured: 0.37 %).
TEST(Collision, HertzRestitutionErrorShrinksAsTheStepToTheFiveQuarters) {
  for (const double restitution : {0.9, 0.5}) {
    const Scene scene = hertz_collision_scene(restitution);
    const double coarse = collide(scene, 0.5e-3, 50).restitution / restitution - 1;
    const double medium = collide(scene, 0.5e-3, 100).restitution / restitution - 1;
    const double fine = collide(scene, 0.5e-3, 400).restitution / restitution - 1;
    ASSERT_GT(fine, 0.0) << "e " << restitution;
    const double order = std::log(coarse / fine) / std::log(8.0);
    EXPECT_GT(order, 1.1) << "e " << restitution;
    EXPECT_LT(order, 1.4) << "e " << restitution;
    EXPECT_LT(std::abs(medium), 5e-3) << "e " << restitution;
    RecordProperty("e_order_e" + std::to_string(restitution), std::to_string(order));
  }
}

}  // namespace
}  // namespace anisogran::testing
