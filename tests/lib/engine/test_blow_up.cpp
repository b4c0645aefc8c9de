// Unstable runs stop with an Error that names the step, the particle and the value.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"

namespace anisogran::testing {
namespace {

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
  options.max_overlap_fraction = std::numeric_limits<double>::infinity();
  options.check_interval = 10;
  Simulation simulation(state, scene, options);
  const std::string message = failure_of(simulation, 100000);
  EXPECT_NE(message.find("energy grew"), std::string::npos) << message;
}

}  // namespace
}  // namespace anisogran::testing
