// Conservation laws of the integrator: energy without dissipation, momentum of the pair forces,
// and the exponential decay of a free particle under background damping alone.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/relax.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"

namespace anisogran::testing {
namespace {

// A relaxed jammed packing (mean overlap ~1e-2 r, relaxed with `relaxing_scene`), set vibrating
// under `scene`, which must dissipate nothing: energy and momentum are conserved.
void expect_energy_and_momentum_conserved(const Scene& relaxing_scene, const Scene& scene) {
  PackingState state = dense_packing(100, 3.0, 0.70, 7);
  {
    Simulation relaxing(state, relaxing_scene);
    ASSERT_EQ(relax(relaxing, RelaxMethod::fire).stopped_by, RelaxStop::equilibrium);
    state = relaxing.state();
  }
  // Random velocities carrying a kinetic energy of 0.1 % of the elastic energy (small vibrations:
  // few contacts open or close, where the force law has its kink and Verlet its largest error).
  randomise_velocities(state, 1.0, 8);
  {
    const Simulation probe(state, scene);
    const double speed = std::sqrt(0.001 * probe.elastic_energy() / probe.kinetic_energy());
    for (Vec3& v : state.particles.velocity) v *= speed;
  }
  Simulation simulation(state, scene);
  ASSERT_GT(simulation.contacts().size(), 150u);  // a jammed network, not a gas
  const double total = simulation.kinetic_energy() + simulation.elastic_energy();
  ASSERT_GT(simulation.kinetic_energy(), 0.0005 * total);

  // Velocity Verlet is symplectic: the energy oscillates, by O(dt^2), around a constant. The
  // drift is the change of its mean over windows of 1000 steps, 1e5 steps apart.
  auto window_mean = [&] {
    double sum = 0;
    for (int s = 0; s < 100; ++s) {
      simulation.advance(10);
      sum += simulation.kinetic_energy() + simulation.elastic_energy();
    }
    return sum / 100;
  };
  double mass = 0, momentum_scale = 0;
  for (std::size_t i = 0; i < state.particles.size(); ++i) {
    mass += state.particles.mass[i];
    momentum_scale += state.particles.mass[i] * state.particles.velocity[i].norm();
  }
  const Vec3 momentum_before = simulation.momentum();
  const double before = window_mean();
  simulation.advance(98000);
  const double after = window_mean();
  EXPECT_LT(std::fabs(after - before) / total, 1e-6) << "before " << before << " after " << after;
  ::testing::Test::RecordProperty("relative_energy_drift",
                                  std::to_string(std::fabs(after - before) / total));
  EXPECT_LT((simulation.momentum() - momentum_before).norm() / momentum_scale, 1e-12);
  EXPECT_GT(simulation.neighbor_list_builds(), 1);  // the particles moved across list builds
}

TEST(Conservation, EnergyAndMomentumWithoutDissipation) {
  expect_energy_and_momentum_conserved(
      paper_scene(), paper_scene(/*contact_damping=*/false, /*background=*/false));
}

// The same with Hertz's law, e = 1 (no Tsuji damping) and no background damping.
TEST(Conservation, HertzEnergyAndMomentumWithoutDissipation) {
  expect_energy_and_momentum_conserved(hertz_scene(0.9), hertz_scene(1.0, /*background=*/false));
}

TEST(Conservation, BackgroundDampingAloneDecaysExponentially) {
  // Free particles of three sizes: m dv/dt = -gamma_b v, so v(t) = v(0) exp(-gamma_b t / m).
  PackingState state;
  state.box.lengths = Vec3::Constant(40e-3);
  add_particle(state, 0.5e-3, Vec3(5e-3, 5e-3, 5e-3), Vec3(0.3, -0.2, 0.1));
  add_particle(state, 1.0e-3, Vec3(20e-3, 20e-3, 20e-3), Vec3(-0.1, 0.2, 0.05));
  add_particle(state, 1.5e-3, Vec3(30e-3, 10e-3, 30e-3), Vec3(0.0, 0.0, -0.4));
  const Scene scene = paper_scene(/*contact_damping=*/true, /*background=*/true);
  Simulation simulation(state, scene);
  const double gamma_b = scene.effect<BackgroundDamping>()->coefficient;
  const double decay_time = state.particles.mass[0] / gamma_b;  // smallest particle
  simulation.advance(static_cast<std::int64_t>(decay_time / simulation.time_step()));
  const PackingState now = simulation.state();
  for (std::size_t i = 0; i < 3; ++i) {
    const double expected = std::exp(-gamma_b * now.time / state.particles.mass[i]);
    for (int a = 0; a < 3; ++a) {
      if (state.particles.velocity[i][a] == 0) {
        EXPECT_EQ(now.particles.velocity[i][a], 0.0);
        continue;
      }
      EXPECT_NEAR(now.particles.velocity[i][a] / state.particles.velocity[i][a], expected, 1e-6)
          << "particle " << i << " axis " << a;
    }
  }
  EXPECT_GT(now.time, decay_time * 0.999);
}

}  // namespace
}  // namespace anisogran::testing
