// The engine state in a checkpoint file (protocols/checkpoint_file.hpp): every member the state
// lists (EngineState::visit_fields) goes to the file and comes back, and the file keeps the names
// and types of its format version (docs/format.md "Checkpoints"), so that checkpoints written
// before stay readable.
#include <gtest/gtest.h>

#include <set>

#include "core/hdf5_file.hpp"
#include "lib/engine/saved_fields_fixtures.hpp"
#include "protocols/checkpoint_file.hpp"
#include "support/test_support.hpp"

namespace anisogran::testing {
namespace {

// Each member holds values of its own (none a default, none another member's): a member that the
// file left out, or read into another, comes back different.
TEST(CheckpointFile, EveryMemberGoesToTheFileAndComesBack) {
  SavedRun saved;
  saved.engine = filled_engine_state();
  const MemberValues expected = member_values(saved.engine);
  const MemberValues defaults = member_values(EngineState{});
  ASSERT_EQ(defaults.size(), expected.size());
  std::set<double> seen;
  std::size_t values = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_FALSE(expected[k].second.empty()) << expected[k].first;
    EXPECT_NE(expected[k].second, defaults[k].second) << expected[k].first;
    seen.insert(expected[k].second.begin(), expected[k].second.end());
    values += expected[k].second.size();
  }
  EXPECT_EQ(seen.size(), values) << "two members share a value";

  ScratchDir dir;
  const std::string path = dir.file("run.checkpoint.h5");
  write_checkpoint(path, "identity", saved);
  const MemberValues actual = member_values(read_checkpoint(path, "identity").engine);
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(actual[k].first, expected[k].first);
    EXPECT_EQ(actual[k].second, expected[k].second) << expected[k].first;
  }
}

// The names, types and lengths of format version 1, as documented: the list of members names
// them once for the writer and the reader alike, so a name changed there would still round-trip
// but no longer read the checkpoints written before.
TEST(CheckpointFile, KeepsTheNamesAndTypesOfItsFormatVersion) {
  SavedRun saved;
  saved.engine = filled_engine_state();
  ScratchDir dir;
  const std::string path = dir.file("run.checkpoint.h5");
  write_checkpoint(path, "identity", saved);
  const hdf5::FileReader file(path, "checkpoint", kCheckpointFormatVersion);
  ASSERT_EQ(kCheckpointFormatVersion, 1);
  const std::size_t n = Fill::kParticles;
  const std::vector<std::pair<std::string, std::size_t>> float64{
      {"position", 3 * n},
      {"velocity", 3 * n},
      {"force", 3 * n},
      {"angular_velocity", 3 * n},
      {"torque", 3 * n},
      {"tangential_displacement", n},
      {"box_lengths", 3},
      {"box_strain", 3},
      {"rate", 3},
      {"path_start_lengths", 3},
      {"path_start_strain", 3},
      {"path", 2 * 4},
      {"neighbor_list/reference_lengths", 3},
      {"neighbor_list/reference_position", 3 * n}};
  for (const auto& [name, size] : float64)
    EXPECT_EQ(file.float64_dataset("/engine/" + name).values.size(), size) << name;
  for (const std::string name :
       {"input_index", "neighbor_list/first", "neighbor_list/partner", "neighbor_list/image",
        "neighbor_list/partner_first", "neighbor_list/partner_pairs"})
    EXPECT_EQ(file.int64_dataset("/engine/" + name).values.size(), n) << name;
  for (const std::string name : {"time_step", "time", "time_base", "lowest_undriven_energy"})
    EXPECT_NO_THROW(file.float_attribute("/engine", name)) << name;
  for (const std::string name : {"step", "step_base", "path_start_step", "path_steps"})
    EXPECT_NO_THROW(file.integer_attribute("/engine", name)) << name;
  EXPECT_NO_THROW(file.float_attribute("/engine/neighbor_list", "range"));
  EXPECT_NO_THROW(file.integer_attribute("/engine/neighbor_list", "builds"));
  EXPECT_EQ(file.attribute_names("/engine").size(), 8u);
  EXPECT_EQ(file.attribute_names("/engine/neighbor_list").size(), 2u);
}

}  // namespace
}  // namespace anisogran::testing
