// The tangential law with history (scene/laws/linear_spring_dashpot_coulomb.hpp) in the engine,
// against closed forms: oblique collisions of two equal spheres (gross sliding: tangential
// impulse mu times the normal one; sticking: the slip of the contact points oscillates at
// sqrt(k_t / m_t), m_t = 2/7 m'); a sticking contact loaded and unloaded tangentially is
// elastic, a sliding one dissipates mu f^n per unit slip; no energy is created; the history
// survives list rebuilds, reorders, engine checkpoints and state files; mu = 0 is the
// frictionless trajectory bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "core/provenance.hpp"
#include "core/state_io.hpp"
#include "engine/force_loop.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "scene/laws/linear_spring_dashpot_coulomb.hpp"
#include "support/shared_state.hpp"

namespace anisogran::testing {
namespace {

constexpr double kNormalStiffness = 1e8;  // k_n, kg/s^2 (the paper's)
constexpr double kRadius = 1e-3;          // m
constexpr double kApproach = 0.1;         // v0, m/s: each sphere's normal speed

// The paper's normal law (undamped unless told) with the tangential law k_t, gamma_t, mu; no
// background damping.
Scene frictional_scene(double tangential_stiffness, double friction_coefficient,
                       double normal_damping = 0.0, double tangential_damping = 0.0) {
  Scene scene;
  scene.name = "frictional";
  scene.normal = std::make_shared<LinearSpringDashpot>(kNormalStiffness, normal_damping);
  scene.tangential = std::make_shared<LinearSpringDashpotCoulomb>(
      tangential_stiffness, tangential_damping, friction_coefficient);
  return scene;
}

double normal_contact_duration() {
  return LinearSpringDashpot(kNormalStiffness, 0.0)
      .contact_duration(ContactPair::equal(kRadius, sphere_mass(kRadius)));
}

struct Oblique {
  Vec3 velocity[2], angular_velocity[2];  // after the collision
  Vec3 slip_before, slip_after;           // tangential velocity of 0's contact point rel. to 1's
  double energy_before = 0, energy_after = 0;  // kinetic (translation + rotation) + elastic, J
  double max_energy = 0;                       // the largest total energy during the contact
};

// Tangential velocity of particle 0's contact point relative to particle 1's.
Vec3 slip(const PackingState& state) {
  const Particles& p = state.particles;
  const Vec3 l = state.box.minimum_image(p.position[0] - p.position[1]);
  const Vec3 n = l.normalized();
  const Vec3 w =
      p.angular_velocity.empty()
          ? Vec3::Zero()
          : Vec3(p.radius[0] * p.angular_velocity[0] + p.radius[1] * p.angular_velocity[1]);
  const Vec3 g = p.velocity[0] - p.velocity[1] - w.cross(n);
  return g - g.dot(n) * n;
}

// Two equal spheres meeting along x (each at normal speed v0), sliding past each other along y
// at relative speed `tangential_speed`, at t_c / 50 (the scene's step), contact after 10 steps;
// offset along y so that their centres pass each other in the middle of the contact (the
// normal then turns symmetrically about x, and its small tilts cancel in the impulses).
Oblique collide_obliquely(const Scene& scene, double tangential_speed) {
  const double t_c = normal_contact_duration();
  const double dt = t_c / 50.0;
  PackingState state;
  state.box.lengths = Vec3::Constant(12e-3);
  const double gap = 10 * kApproach * dt, offset = 35 * dt * tangential_speed;
  add_particle(state, kRadius, Vec3(6e-3 - kRadius - gap, 6e-3 - 0.5 * offset, 6e-3),
               Vec3(kApproach, 0.5 * tangential_speed, 0));
  add_particle(state, kRadius, Vec3(6e-3 + kRadius + gap, 6e-3 + 0.5 * offset, 6e-3),
               Vec3(-kApproach, -0.5 * tangential_speed, 0));
  SimulationOptions options;
  options.time_step = dt;
  Simulation simulation(state, scene, options);
  Oblique out;
  out.slip_before = slip(simulation.state());
  out.energy_before = simulation.kinetic_energy() + simulation.elastic_energy();
  for (int step = 0; step < 20 + 100; ++step) {
    simulation.advance(1);
    out.max_energy =
        std::max(out.max_energy, simulation.kinetic_energy() + simulation.elastic_energy());
  }
  EXPECT_TRUE(simulation.contacts().empty()) << "still in contact";
  const PackingState after = simulation.state();
  for (int k = 0; k < 2; ++k) {
    out.velocity[k] = after.particles.velocity[static_cast<std::size_t>(k)];
    out.angular_velocity[k] = after.particles.angular_velocity[static_cast<std::size_t>(k)];
  }
  out.slip_after = slip(after);
  out.energy_after = simulation.kinetic_energy() + simulation.elastic_energy();
  return out;
}

// Gross sliding from touch to separation (k_t v_t > mu k_n 2 v0, and the slip 0.4 m/s loses only
// 14 mu v0 = 0.14 m/s): the tangential impulse is mu times the normal one, J_n = 2 m v0 for this
// undamped law. The spin gives J_t exactly (torque r |f_t|, f_t normal to n): w = (5/2) J_t /
// (m r) for both spheres; J_n is the rest of the momentum change; the slip drops by 7 J_t / m.
TEST(Friction, GrossSlidingCollisionHasTheCoulombImpulse) {
  const double mu = 0.1, tangential_speed = 0.4;
  const Oblique c =
      collide_obliquely(frictional_scene(2.0 / 7.0 * kNormalStiffness, mu), tangential_speed);
  const double m = sphere_mass(kRadius);
  // Torque on 0 (-r n) x f_t about -z (n ~ -x, f_t ~ -y): w_z = -(5/2) J_t / (m r).
  const double tangential_impulse = -c.angular_velocity[0].z() * m * kRadius / 2.5;
  EXPECT_EQ(c.angular_velocity[0], c.angular_velocity[1]);  // equal spheres
  const Vec3 momentum_change = m * (c.velocity[0] - Vec3(kApproach, 0.5 * tangential_speed, 0));
  const double normal_impulse =
      std::sqrt(momentum_change.squaredNorm() - tangential_impulse * tangential_impulse);
  EXPECT_NEAR(normal_impulse / (2.0 * m * kApproach), 1.0, 1e-3);      // elastic normal law
  EXPECT_NEAR(tangential_impulse / (mu * normal_impulse), 1.0, 1e-6);  // Coulomb, every step
  EXPECT_NEAR((c.velocity[0] + c.velocity[1]).norm(), 0.0, 1e-15);     // momentum
  // (to 1e-3: the normal turns by ~1e-3 rad during the contact)
  EXPECT_NEAR(c.slip_after.norm(), tangential_speed - 7.0 * tangential_impulse / m,
              1e-3 * tangential_speed);
  EXPECT_NEAR(tangential_speed - c.slip_after.norm(), 14.0 * mu * kApproach,
              2e-3 * 14.0 * mu * kApproach);
  EXPECT_LT(c.energy_after, c.energy_before);  // sliding dissipates
  EXPECT_LE(c.max_energy, c.energy_before * (1 + 1e-9));
}

// Sticking throughout (mu = 10): the slip of the contact points is an undamped oscillation
// s(t) = s0 cos(sqrt(k_t / m_t) t), m_t = (2/7) m', for the contact's duration t_c = pi
// sqrt(m' / k_n). With k_t = (2/7) k_n the two frequencies are equal: the slip reverses
// (tangential restitution 1) and the spring is relaxed at separation, so no energy is lost;
// with k_t = k_n / 14 the contact lasts a quarter period and the slip ends at zero.
TEST(Friction, StickingCollisionFollowsTheTangentialOscillation) {
  const double tangential_speed = 0.4;
  const Oblique reversed =
      collide_obliquely(frictional_scene(2.0 / 7.0 * kNormalStiffness, 10.0), tangential_speed);
  EXPECT_NEAR(reversed.slip_after.y() / reversed.slip_before.y(), -1.0, 2e-3);
  EXPECT_NEAR(reversed.energy_after / reversed.energy_before, 1.0, 1e-4);
  EXPECT_LE(reversed.max_energy, reversed.energy_before * (1 + 1e-3));
  const Oblique stopped =
      collide_obliquely(frictional_scene(kNormalStiffness / 14.0, 10.0), tangential_speed);
  // To one step of the oscillation's phase, sqrt(k_t / m_t) dt = (pi / 2) / 50: the spring starts
  // at touch and stops at separation between step points (this contact starts on a step).
  EXPECT_NEAR(stopped.slip_after.y() / stopped.slip_before.y(), 0.0, M_PI / 2 / 50);
  EXPECT_LE(stopped.energy_after, stopped.energy_before);  // the spring's energy is dropped
}

// No energy created, sliding or sticking, at any incidence: damped laws lose energy. Undamped
// ones never end above the start by more than velocity Verlet's error, nor exceed it during the
// contact by more than its fluctuation, measured on the energy of the relative motion that the
// contact acts on, E_rel = m' (2 v0)^2 / 2 + m_t v_t^2 / 2 (normal and sticking tangential
// oscillations, m_t = 2/7 m'): at the end within 1e-4 E_rel (a frictionless rebound of this
// phase ends 3e-5 of its normal energy above the start), during it within 5e-3 E_rel
// ((omega dt)^2 / 8 = 1.7e-3 for the stiffest tangential spring tested, k_t = k_n). (With a
// tangential dashpot the spring of a sliding contact also holds the dashpot's force,
// -k_t xi = f_t + gamma_t v_t, as in LAMMPS' linear_history, so its energy during the contact is
// no bound on the work done; only the end is compared there.)
TEST(Friction, CollisionsNeverCreateEnergy) {
  const double reduced = 0.5 * sphere_mass(kRadius);
  for (const double mu : {0.0, 0.05, 0.5, 5.0})
    for (const double tangential_speed : {0.01, 0.2, 1.0, 5.0}) {
      const std::string label =
          "mu " + std::to_string(mu) + ", v_t " + std::to_string(tangential_speed);
      const Oblique damped = collide_obliquely(
          frictional_scene(2.0 / 7.0 * kNormalStiffness, mu, 1.0, 0.5), tangential_speed);
      EXPECT_LT(damped.energy_after, damped.energy_before) << label;
      const double relative_energy =
          0.5 * reduced * 4.0 * kApproach * kApproach +
          0.5 * (2.0 / 7.0) * reduced * tangential_speed * tangential_speed;
      for (const double ratio : {2.0 / 7.0, 1.0, 0.1}) {
        const Oblique c =
            collide_obliquely(frictional_scene(ratio * kNormalStiffness, mu), tangential_speed);
        EXPECT_LE(c.energy_after, c.energy_before + 1e-4 * relative_energy)
            << label << ", k_t/k_n " << ratio;
        EXPECT_LE(c.max_energy, c.energy_before + 5e-3 * relative_energy)
            << label << ", k_t/k_n " << ratio;
      }
    }
}

// The force loop alone on two overlapping spheres (overlap 1 % of r, f^n = k_n delta) whose
// contact points are made to slip along y at speed u for `steps` steps and back: sticking
// (load below mu f^n), the stretch is u t and f_t = -k_t u t, and unloading returns both to zero:
// the work of f_t over the cycle is zero. Past the limit the force stays at mu f^n and the
// cycle dissipates.
struct LoadCycle {
  double peak_force = 0;  // |f_t| at the turning point, N
  double end_force = 0;   // f_t . y after unloading, N
  double work = 0;        // work of f_t on the slip over the cycle, J
};

LoadCycle tangential_load_cycle(double friction_coefficient, double slip_speed, int steps) {
  const double k_t = 2.0 / 7.0 * kNormalStiffness, dt = 1e-8;
  const Scene scene = frictional_scene(k_t, friction_coefficient);
  PackingState state;
  state.box.lengths = Vec3::Constant(12e-3);
  const double overlap = 0.01 * kRadius;
  add_particle(state, kRadius, Vec3(6e-3 - kRadius + overlap / 2, 6e-3, 6e-3));
  add_particle(state, kRadius, Vec3(6e-3 + kRadius - overlap / 2, 6e-3, 6e-3));
  ParticleArrays particles = ParticleArrays::from(state.particles);
  particles.enable_rotation({});
  NeighborList list(0.1 * kRadius);
  list.build(particles, state.box.lengths, /*reorder=*/false);
  PairArrays pairs;
  pairs.force.resize(3 * list.pair_count());
  pairs.tangential_displacement.assign(3 * list.pair_count(), 0.0);
  const std::unique_ptr<ForceLoop> loop = make_force_loop(scene);
  ForceInput input{list, NeighborList::image_shifts(state.box.lengths), Vec3::Zero()};
  input.history_time_step = dt;
  // Particle 0 is at lower x: its contact point moves with +u y relative to 1's.
  const std::size_t first = particles.id[0] == 100 ? 0 : 1;
  LoadCycle out;
  for (int phase = 0; phase < 2; ++phase) {
    const double u = phase == 0 ? slip_speed : -slip_speed;
    for (std::size_t i = 0; i < 2; ++i) {
      particles.velocity[3 * i + 1] = i == first ? u : 0.0;
      particles.predicted_velocity = particles.velocity;
    }
    for (int s = 0; s < steps; ++s) {
      loop->compute(input, particles.predicted_velocity, particles, pairs);
      const double force = particles.force[3 * first + 1];
      out.work += force * u * dt;  // f_t on 0 times 0's slip
    }
    if (phase == 0) out.peak_force = std::fabs(particles.force[3 * first + 1]);
  }
  out.end_force = particles.force[3 * first + 1];
  return out;
}

TEST(Friction, StickingContactIsElasticUnderASmallTangentialLoad) {
  const double k_t = 2.0 / 7.0 * kNormalStiffness, u = 1e-3, dt = 1e-8;
  const int steps = 100;  // stretch u t = 1e-9 m, |f_t| = 0.029 N < mu f^n = 500 N
  const LoadCycle cycle = tangential_load_cycle(0.5, u, steps);
  // Stretch after the load phase: steps dt u (the slip of each step); f_t = -k_t xi.
  EXPECT_NEAR(cycle.peak_force / (k_t * steps * dt * u), 1.0, 1e-9);
  EXPECT_NEAR(cycle.end_force, 0.0, 1e-12 * cycle.peak_force);
  // Work over the cycle: zero but for the rectangle rule of this driving (the force of a step
  // sees the stretch after it), -steps k_t (u dt)^2, i.e. 2/steps of the peak spring energy.
  EXPECT_NEAR(cycle.work / (-steps * k_t * u * dt * u * dt), 1.0, 1e-9);
}

TEST(Friction, SlidingContactDissipatesTheCoulombWork) {
  const double mu = 0.01, u = 1.0, dt = 1e-8;
  const int steps = 1000;  // stretch would reach 1e-5 m: |f_t| 286 N > mu f^n = 10 N
  const LoadCycle cycle = tangential_load_cycle(mu, u, steps);
  const double limit = mu * kNormalStiffness * 0.01 * kRadius;
  EXPECT_NEAR(cycle.peak_force / limit, 1.0, 1e-12);
  EXPECT_NEAR(cycle.end_force / limit, 1.0, 1e-12);  // the spring is now stretched the other way
  // Work: -mu f^n per unit slip, over 2 steps dt u of slip, less the elastic loading at the
  // start and at the reversal (at most 2 mu f^n (mu f^n / k_t) each).
  const double slip_length = 2.0 * steps * dt * u;
  EXPECT_LT(cycle.work, -limit * (slip_length - 4.0 * limit / (2.0 / 7.0 * kNormalStiffness)));
  EXPECT_GT(cycle.work, -limit * slip_length * (1 + 1e-9));
}

// A jammed packing (the paper's scene, compressed to nu = 0.66), stirred and spun.
PackingState overlapping_packing() {
  static const PackingState jammed =
      *shared_state("friction_jammed", [] { return dense_packing(150, 3.0, 0.66, 11, 8000); });
  PackingState state = jammed;
  randomise_velocities(state, 0.05, 12);
  for (std::size_t i = 0; i < state.particles.size(); ++i)
    state.particles.angular_velocity.push_back(Vec3(10.0 * static_cast<double>(i % 3), -20.0, 5.0));
  return state;
}

// engine_state() / restore(): the continuation is bit for bit the uninterrupted run's.
TEST(Friction, RestoredEngineStateContinuesBitForBit) {
  const PackingState start = overlapping_packing();
  Scene scene = frictional_scene(2.0 / 7.0 * kNormalStiffness, 0.5, 1.0, 0.5);
  Simulation uninterrupted(start, scene);
  uninterrupted.advance(700);
  const EngineState saved = uninterrupted.engine_state();
  uninterrupted.advance(800);
  Simulation resumed(start, scene);
  resumed.restore(saved);
  resumed.advance(800);
  const EngineState a = uninterrupted.engine_state(), b = resumed.engine_state();
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
  EXPECT_EQ(a.tangential_displacement, b.tangential_displacement);
}

// The tangential pass and the torques are summed in a fixed order: 1 and 2 threads give the
// same bits (N = 700, above the serial threshold of 512 particles).
TEST(Friction, ResultsDoNotDependOnTheThreadCount) {
  PackingState start = dense_packing(700, 3.0, 0.66, 13, 6000);
  randomise_velocities(start, 0.05, 14);
  const Scene scene = frictional_scene(2.0 / 7.0 * kNormalStiffness, 0.5, 1.0, 0.5);
  const auto run = [&](int threads) {
    omp_set_num_threads(threads);
    Simulation simulation(start, scene);
    simulation.set_strain_path(StrainPath::undrained_shear(100.0, 600 * simulation.time_step()));
    simulation.advance_path();
    return simulation.engine_state();
  };
  const EngineState one = run(1), two = run(2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one.position, two.position);
  EXPECT_EQ(one.angular_velocity, two.angular_velocity);
  EXPECT_EQ(one.tangential_displacement, two.tangential_displacement);
}

// A state file (format version 2) carries everything of friction a new run needs: a run from
// the file read back is bit for bit the run from the state in memory, and the history matters
// (without it the run differs).
TEST(Friction, StateFileWithContactHistoryContinuesBitForBit) {
  ScratchDir dir;
  const Scene scene = frictional_scene(2.0 / 7.0 * kNormalStiffness, 0.5, 1.0, 0.5);
  PackingState state = [&] {
    Simulation simulation(overlapping_packing(), scene);
    simulation.advance(700);
    return simulation.state();
  }();
  ASSERT_GT(state.contact_history.size(), 50u);
  state.scene_yaml = "name: frictional\n";
  const char* argv[] = {"test_friction"};
  state.provenance = make_provenance("test_friction", 1, argv, {});
  const std::string path = dir.file("frictional.h5");
  write_state(path, state);
  const PackingState back = read_state(path);
  EXPECT_EQ(back.contact_history.ids, state.contact_history.ids);
  const auto continued = [&](const PackingState& from) {
    Simulation simulation(from, scene);
    simulation.advance(800);
    return simulation.engine_state();
  };
  const EngineState from_memory = continued(state), from_file = continued(back);
  EXPECT_EQ(from_memory.position, from_file.position);
  EXPECT_EQ(from_memory.angular_velocity, from_file.angular_velocity);
  EXPECT_EQ(from_memory.tangential_displacement, from_file.tangential_displacement);
  PackingState forgotten = back;
  forgotten.contact_history = {};
  EXPECT_NE(continued(forgotten).position, from_file.position);
}

// A frictionless state file (version 1, no angular velocities, no history) starts a frictional
// run at rest in rotation, with fresh contacts.
TEST(Friction, VersionOneStateStartsAFrictionalRun) {
  PackingState start = overlapping_packing();
  start.particles.angular_velocity.clear();
  const Scene scene = frictional_scene(2.0 / 7.0 * kNormalStiffness, 0.5, 1.0, 0.5);
  Simulation simulation(start, scene);
  EXPECT_EQ(simulation.state().particles.angular_velocity,
            std::vector<Vec3>(start.particles.size(), Vec3::Zero()));
  simulation.advance(200);
  EXPECT_GT(simulation.state().contact_history.size(), 0u);
}

// Background damping slows a free sphere's spin at the rate of its velocity, exp(-gamma_b t/m)
// (torque -gamma_b (I/m) w), so a rattler's spin decays like its motion.
TEST(Friction, BackgroundDampingSlowsASpinLikeAVelocity) {
  Scene scene = frictional_scene(2.0 / 7.0 * kNormalStiffness, 0.5);
  scene.set_effect(std::make_shared<BackgroundDamping>(0.1));
  PackingState state;
  state.box.lengths = Vec3::Constant(12e-3);
  add_particle(state, kRadius, Vec3::Constant(6e-3), Vec3(0.1, 0, 0));
  state.particles.angular_velocity = {Vec3(0, 0, 100.0)};
  SimulationOptions options;
  options.time_step = 1e-8;  // gamma_b dt / m = 1.2e-4, the order of the scene's
  Simulation simulation(state, scene, options);
  simulation.advance(20000);
  const double decay = std::exp(-0.1 * simulation.time() / sphere_mass(kRadius));
  const PackingState after = simulation.state();
  EXPECT_NEAR(after.particles.angular_velocity[0].z() / (100.0 * decay), 1.0, 1e-6);
  EXPECT_NEAR(after.particles.angular_velocity[0].z() / 100.0,
              after.particles.velocity[0].x() / 0.1, 1e-12);
}

// mu = 0 clips every tangential force to zero: the frictional engine then follows the
// frictionless trajectory bit for bit (the tangential pass adds exact zeros), and a frictionless
// scene's state has neither angular velocities nor history.
TEST(Friction, ZeroFrictionIsTheFrictionlessTrajectory) {
  PackingState start = overlapping_packing();
  start.particles.angular_velocity.clear();
  SimulationOptions options;
  options.time_step = 4e-9;
  Scene frictionless = frictional_scene(2.0 / 7.0 * kNormalStiffness, 0.0, 1.0, 0.5);
  const Scene with_zero_mu = frictionless;
  frictionless.tangential.reset();
  Simulation a(start, frictionless, options), b(start, with_zero_mu, options);
  a.advance(1000);
  b.advance(1000);
  EXPECT_EQ(a.engine_state().position, b.engine_state().position);
  EXPECT_EQ(a.engine_state().velocity, b.engine_state().velocity);
  EXPECT_TRUE(a.state().particles.angular_velocity.empty());
  EXPECT_EQ(a.state().contact_history.size(), 0u);
  EXPECT_TRUE(a.engine_state().angular_velocity.empty());
}

}  // namespace
}  // namespace anisogran::testing
