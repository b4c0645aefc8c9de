// A frictional run's checkpoint file (protocols/checkpoint_file.hpp): the angular velocities,
// torques and contact history go to the file and come back bit for bit, and a run restored from
// it continues as the uninterrupted one, bit for bit.
#include <gtest/gtest.h>

#include "lib/engine/engine_fixtures.hpp"
#include "protocols/checkpoint_file.hpp"
#include "scene/laws/linear_spring_dashpot_coulomb.hpp"

namespace anisogran::testing {
namespace {

TEST(FrictionCheckpoint, FileRoundTripContinuesBitForBit) {
  ScratchDir dir;
  Scene scene = paper_scene();
  scene.name = "frictional";
  scene.tangential = std::make_shared<LinearSpringDashpotCoulomb>(2.0 / 7.0 * 1e8, 2.0 / 7.0, 0.5);
  PackingState start = dense_packing(150, 3.0, 0.66, 5, 8000);
  randomise_velocities(start, 0.05, 6);
  Simulation uninterrupted(start, scene);
  uninterrupted.set_strain_path(
      StrainPath::undrained_shear(100.0, 1500 * uninterrupted.time_step()));
  uninterrupted.advance(700);
  SavedRun saved;
  saved.engine = uninterrupted.engine_state();
  ASSERT_FALSE(saved.engine.tangential_displacement.empty());
  const std::string path = dir.file("run.checkpoint.h5");
  write_checkpoint(path, "identity", saved);
  const SavedRun back = read_checkpoint(path, "identity");
  EXPECT_EQ(back.engine.angular_velocity, saved.engine.angular_velocity);
  EXPECT_EQ(back.engine.torque, saved.engine.torque);
  EXPECT_EQ(back.engine.tangential_displacement, saved.engine.tangential_displacement);

  uninterrupted.advance(800);
  Simulation resumed(start, scene);
  resumed.restore(back.engine);
  resumed.advance(800);
  const EngineState a = uninterrupted.engine_state(), b = resumed.engine_state();
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
  EXPECT_EQ(a.tangential_displacement, b.tangential_displacement);
  EXPECT_EQ(a.box.lengths, b.box.lengths);
}

// A frictionless run's checkpoint has no friction datasets.
TEST(FrictionCheckpoint, FrictionlessCheckpointHasNoFriction) {
  ScratchDir dir;
  Simulation simulation(dense_packing(60, 2.0, 0.62, 7, 4000), paper_scene());
  simulation.advance(10);
  SavedRun saved;
  saved.engine = simulation.engine_state();
  const std::string path = dir.file("run.checkpoint.h5");
  write_checkpoint(path, "identity", saved);
  const SavedRun back = read_checkpoint(path, "identity");
  EXPECT_TRUE(back.engine.angular_velocity.empty());
  EXPECT_TRUE(back.engine.tangential_displacement.empty());
}

}  // namespace
}  // namespace anisogran::testing
