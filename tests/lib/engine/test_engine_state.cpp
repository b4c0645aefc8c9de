// The engine state's list of members (EngineState::visit_fields, engine/saved_fields.hpp): it
// names every member of the structs it covers, and Simulation::restore() followed by
// engine_state() gives every member back.
#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "saved_fields_fixtures.hpp"

namespace anisogran::testing {
namespace {

// A member added to one of these structs but not to its visit_fields would be neither saved nor
// read back nor checked: the sizes of the visited members would then sum to less than the
// struct's size. Every member is 8-byte aligned, so the structs have no padding and a complete
// list sums to the size exactly; a member of smaller alignment (a bool) fails this check until
// the members are laid out again or the check allows for its padding.
TEST(EngineState, VisitFieldsNamesEveryMember) {
  EXPECT_EQ(visited_bytes<EngineState>(), sizeof(EngineState));
  EXPECT_EQ(visited_bytes<RunState>(), sizeof(RunState));
  EXPECT_EQ(visited_bytes<NeighborList::Saved>(), sizeof(NeighborList::Saved));
}

// A frictional run that has changed its time step (the time and step bases move), followed a
// strain path to its end and been checked for blow-up while undriven (the lowest energy is set):
// a new Simulation given its engine state by restore() gives back every member.
TEST(EngineState, RestoreThenEngineStateGivesEveryMemberBack) {
  const Scene scene = load_scene(source_path("config/scenes/frictional.yaml"));
  PackingState start = dense_packing(120, 2.0, 0.64, 9, 6000);
  randomise_velocities(start, 0.05, 10);
  Simulation run(start, scene);
  run.advance(100);
  run.set_time_step(0.9 * run.time_step());
  run.set_strain_path(StrainPath::undrained_shear(100.0, 300 * run.time_step()));
  run.advance(700);
  const EngineState saved = run.engine_state();
  ASSERT_TRUE(saved.has_tangential_law());
  ASSERT_FALSE(saved.tangential_displacement.empty());
  ASSERT_FALSE(saved.run.path.empty());
  ASSERT_TRUE(saved.run.lowest_undriven_energy.has_value());
  ASSERT_NE(saved.run.step_base, start.step);

  Simulation restored(start, scene);
  restored.restore(saved);
  const MemberValues expected = member_values(saved),
                     actual = member_values(restored.engine_state());
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(actual[k].first, expected[k].first);
    EXPECT_EQ(actual[k].second, expected[k].second) << expected[k].first;
  }
}

}  // namespace
}  // namespace anisogran::testing
