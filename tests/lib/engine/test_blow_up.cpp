// Unstable runs stop with an Error that names the step, the particle and the value.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "engine/force_loop.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "support/shared_state.hpp"

namespace anisogran::testing {
namespace {

// 600 spheres (> kParallelMinimum, for the parallel path) compressed past jamming: built once per
// ctest run (shared_state), for the two tests below that start from it.
PackingState jammed_600() {
  return *shared_state("blow_up_jammed_600", [] { return dense_packing(600, 3.0, 0.72, 43); });
}

std::string failure_of(Simulation& simulation, std::int64_t steps) {
  try {
    simulation.advance(steps);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(BlowUp, TooLargeTimeStepIsDetected) {
  const PackingState state = dense_packing(100, 3.0, 0.70, 41);
  const Scene scene = paper_scene();
  SimulationOptions options;
  // Velocity Verlet is unstable beyond dt = 2/omega = (2/pi) t_c for the stiffest pair.
  options.time_step = 1.5 * Simulation(state, scene).smallest_contact_duration();
  Simulation simulation(state, scene, options);
  const std::string message = failure_of(simulation, 100000);
  ASSERT_FALSE(message.empty()) << "no blow-up detected";
  EXPECT_NE(message.find("at step"), std::string::npos) << message;
  EXPECT_NE(message.find("particle id"), std::string::npos) << message;
  EXPECT_NE(message.find("time step"), std::string::npos) << message;
}

// The overlap limit can sit far above what a stable packing reaches because an unstable run is
// caught anyway: at a barely unstable step (0.66 t_c of the smallest pair, just above Verlet's
// (2/pi) t_c = 0.637 t_c) and beyond, held (the energy criterion stops it) or sheared (the
// overlap does), the limit 1 stops the run at most one check (200 steps) after the limit 0.5.
// Measured: held, energy at step 400, 200, 200 for 0.66, 0.7, 0.8 t_c with either limit;
// sheared, overlap at 8000 against 8200 for 0.66 t_c, at the first check beyond.
TEST(BlowUp, RaisingTheOverlapLimitToOneDelaysDetectionByAtMostOneCheck) {
  const PackingState state = dense_packing(100, 3.0, 0.70, 41);
  const Scene scene = paper_scene();
  const SimulationOptions defaults;
  const double smallest = Simulation(state, scene).smallest_contact_duration();
  for (const double fraction : {0.66, 0.7, 0.8})
    for (const bool sheared : {false, true}) {
      const auto detected_after = [&](double limit) -> std::int64_t {
        SimulationOptions options;
        options.time_step = fraction * smallest;
        options.relative_overlap_limit = limit;
        Simulation simulation(state, scene, options);
        if (sheared) simulation.set_strain_path(StrainPath::undrained_shear(10.0, 1.0));
        if (failure_of(simulation, 50000).empty()) return -1;
        return simulation.step() - state.step;
      };
      const std::int64_t at_half = detected_after(0.5), at_one = detected_after(1.0);
      std::cout << fraction << " t_c, " << (sheared ? "sheared" : "held") << ": detected after "
                << at_half << " (limit 0.5) and " << at_one << " (limit 1) steps\n";
      ASSERT_GT(at_half, 0) << fraction << (sheared ? " sheared" : " held");
      ASSERT_GT(at_one, 0) << fraction << (sheared ? " sheared" : " held");
      EXPECT_LE(at_one - at_half, defaults.check_interval) << fraction;
    }
}

TEST(BlowUp, StableRunIsNotFlagged) {
  const PackingState state = dense_packing(100, 3.0, 0.70, 41);
  Simulation simulation(state, paper_scene());
  EXPECT_EQ(failure_of(simulation, 5000), "");
}

TEST(BlowUp, EnergyGrowthWithoutDrivingIsDetected) {
  // Unstable (dt above (2/pi) t_c of the smallest pair) and undamped, with the overlap limit
  // lifted and frequent checks: the energy criterion sees the growth before values overflow.
  const PackingState state = dense_packing(100, 3.0, 0.70, 41);
  const Scene scene = paper_scene(/*contact_damping=*/false, /*background=*/false);
  SimulationOptions options;
  options.time_step = 0.7 * Simulation(state, scene).smallest_contact_duration();
  options.relative_overlap_limit = std::numeric_limits<double>::infinity();
  options.check_interval = 10;
  Simulation simulation(state, scene, options);
  const std::string message = failure_of(simulation, 100000);
  EXPECT_NE(message.find("energy grew"), std::string::npos) << message;
}

TEST(BlowUp, LargestOverlapIsThatOfTheContactList) {
  // The check's parallel pass against the contact list it replaces, on a packing large enough
  // (600 > kParallelMinimum) for the parallel path and compressed past jamming.
  const PackingState state = jammed_600();
  ParticleArrays particles = ParticleArrays::from(state.particles);
  double mean_radius = 0.0;
  for (double r : particles.radius) mean_radius += r / static_cast<double>(particles.size());
  NeighborList list(0.15 * mean_radius);
  list.build(particles, state.box.lengths, /*reorder=*/true);
  const std::unique_ptr<ForceLoop> loop = make_force_loop(paper_scene());
  const ForceInput input{list, NeighborList::image_shifts(state.box.lengths), Vec3::Zero()};
  double largest = 0.0;
  const ContactList contacts = loop->contacts(input, particles);
  for (const Contact& contact : contacts)
    largest = std::max(largest, contact.overlap / std::min(particles.radius[contact.i],
                                                           particles.radius[contact.j]));
  ASSERT_GT(contacts.size(), 600u);
  ASSERT_GT(largest, 0.0);
  EXPECT_EQ(loop->largest_relative_overlap(input, particles), largest);
}

TEST(BlowUp, OverlapAboveTheLimitNamesThePair) {
  // A limit below the packing's own largest overlap: the first check names a pair.
  const PackingState state = jammed_600();
  SimulationOptions options;
  options.relative_overlap_limit = 1e-6;
  options.check_interval = 1;
  Simulation simulation(state, paper_scene(), options);
  const std::string message = failure_of(simulation, 1);
  EXPECT_NE(message.find("of the smaller radius (limit 1e-06)"), std::string::npos) << message;
  EXPECT_NE(message.find("at step " + std::to_string(state.step + 1) + " "), std::string::npos)
      << message;
  const std::size_t first = message.find("particle id");
  ASSERT_NE(first, std::string::npos) << message;
  EXPECT_NE(message.find("particle id", first + 1), std::string::npos)
      << "the message names one particle of the pair: " << message;
}

}  // namespace
}  // namespace anisogran::testing
