// The start every state-reading tool shares (app/tool.hpp): the plan is checked before anything
// is read, the state and its scene are found, the inputs and provenance name --in and --scene,
// and run-time failures name --in while command-line ones stay usage errors.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "app/command_line.hpp"
#include "app/tool.hpp"
#include "core/state_io.hpp"
#include "support/test_support.hpp"

namespace anisogran::testing {
namespace {

PackingState two_particle_state() {
  PackingState state;
  state.box.lengths = Vec3(1e-2, 1e-2, 1e-2);
  state.particles.resize(2);
  for (std::size_t i = 0; i < 2; ++i) {
    state.particles.id[i] = static_cast<std::int64_t>(i);
    state.particles.radius[i] = 1e-3;
    state.particles.mass[i] = 8e-6;
    state.particles.position[i] = Vec3(2e-3 + 4e-3 * static_cast<double>(i), 5e-3, 5e-3);
    state.particles.velocity[i] = Vec3(0.1, 0, 0);
  }
  std::ifstream paper(source_path("config/scenes/paper.yaml"));
  state.scene_yaml.assign(std::istreambuf_iterator<char>(paper), {});
  const char* argv[] = {"test_tool"};
  state.provenance = make_provenance("test_tool", 1, argv, {});
  return state;
}

struct StateInputTest : ::testing::Test {
  ScratchDir dir;
  CLI::App app{"test", "sometool"};
  CommonOptions common;
  std::vector<std::string> words{"sometool", "--in", "state.h5"};
  std::vector<char*> argv;
  void SetUp() override {
    common.in = dir.file("state.h5");
    write_state(common.in, two_particle_state());
    for (auto& word : words) argv.push_back(word.data());
  }
  StateInput read(OutputPlan& plan, const PerturbationCommandLine* perturbation = nullptr) {
    return read_state_input(app, static_cast<int>(argv.size()), argv.data(), common, plan,
                            perturbation);
  }
};

TEST_F(StateInputTest, ReadsTheStateWithItsStoredSceneAndNamesOnlyTheInput) {
  OutputPlan plan;
  const StateInput input = read(plan);
  EXPECT_EQ(input.state.particles.size(), 2u);
  EXPECT_EQ(input.scene.name, "paper");
  EXPECT_EQ(input.inputs, std::vector<std::string>{common.in});
  EXPECT_EQ(input.provenance.tool, "sometool");
  ASSERT_EQ(input.provenance.parent_sha256.size(), 1u);
  EXPECT_EQ(input.provenance.parent_sha256.at(common.in), sha256_file(common.in));
  EXPECT_EQ(plan.inputs(), std::vector<std::string>{common.in});  // --scene not given: skipped
}

TEST_F(StateInputTest, AGivenSceneReplacesTheStoredOneAndIsAnInput) {
  common.scene = source_path("config/scenes/hertz.yaml");
  OutputPlan plan;
  const StateInput input = read(plan);
  EXPECT_EQ(input.scene.name, "hertz");
  EXPECT_EQ(input.inputs, (std::vector<std::string>{common.in, common.scene}));
  EXPECT_EQ(input.provenance.parent_sha256.size(), 2u);
}

TEST_F(StateInputTest, ThePlanIsCheckedBeforeTheStateIsRead) {
  // An output on the input is a usage error, found before a byte of the state is read: the
  // state file is corrupt here, and the error is still the plan's.
  std::ofstream(common.in, std::ios::trunc) << "not HDF5";
  OutputPlan plan;
  plan.output("--out", common.in);
  EXPECT_THROW(read(plan), UsageError);
}

TEST_F(StateInputTest, AMissingSceneFileIsAUsageError) {
  common.scene = dir.file("absent.yaml");
  OutputPlan plan;
  EXPECT_THROW(read(plan), UsageError);
}

TEST_F(StateInputTest, ThePerturbationIsAppliedWhenGivenAndOnlyThen) {
  OutputPlan plain_plan, perturbed_plan;
  const StateInput plain = read(plain_plan);
  PerturbationCommandLine perturbation;
  perturbation.relative = 0.5;
  const StateInput perturbed = read(perturbed_plan, &perturbation);
  EXPECT_EQ(plain.state.particles.velocity[0], two_particle_state().particles.velocity[0]);
  EXPECT_NE(perturbed.state.particles.velocity[0], plain.state.particles.velocity[0]);
}

TEST(NamingInput, PrefixesRunTimeErrorsAndPassesUsageErrorsAndInterruptions) {
  try {
    naming_input("in.h5", []() -> int { throw Error("unstable"); });
    FAIL() << "no error";
  } catch (const UsageError&) {
    FAIL() << "a run-time error became a usage error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "in.h5: unstable");
  }
  try {
    naming_input("in.h5", []() -> int { throw UsageError("--rate 0: too slow"); });
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--rate 0: too slow");
  }
  EXPECT_THROW(naming_input("in.h5", []() -> int { throw Interrupted("stopped"); }), Interrupted);
  EXPECT_EQ(naming_input("in.h5", [] { return 7; }), 7);
}

}  // namespace
}  // namespace anisogran::testing
