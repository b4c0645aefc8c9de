// The generate tool: help, reproducibility for a seed, the options it refuses (exit code, one
// message naming the option, no output), and never writing over its input.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/state_io.hpp"
#include "measures/packing.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

template <typename T>
bool bit_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool bit_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].data(), b[i].data(), 3 * sizeof(double)) != 0) return false;
  return true;
}

bool bit_equal(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

// Runs generate with the working folder set to `dir`, so that the command line stored in the
// file (which names --out) is the same for two runs in two folders.
ToolResult generate_in(const fs::path& dir, const std::vector<std::string>& args) {
  const fs::path before = fs::current_path();
  fs::current_path(dir);
  const ToolResult r = run_tool("generate", args);
  fs::current_path(before);
  return r;
}

TEST(GenerateTool, HelpExitsZeroAndStatesUnitsAndDefaults) {
  const ToolResult r = run_tool("generate", {"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* fragment : {"--n", "--w", "--nu", "--radius", "--density", "--velocity",
                               "--seed", "--out", "[m]", "[kg/m^3]", "[m/s]", "9261", "0.3"})
    EXPECT_TRUE(contains(r.out, fragment)) << "'" << fragment << "' not in --help:\n" << r.out;
}

TEST(GenerateTool, SameSeedGivesTheSameStateDifferentSeedADifferentOne) {
  ScratchDir a, b, c;
  const std::vector<std::string> args{"--n",    "150", "--w",   "3",      "--nu",   "0.3",
                                      "--seed", "7",   "--out", "gas.h5", "--quiet"};
  ASSERT_EQ(generate_in(a.path(), args).exit_code, 0);
  ASSERT_EQ(generate_in(b.path(), args).exit_code, 0);
  auto other = args;
  other[7] = "8";
  ASSERT_EQ(generate_in(c.path(), other).exit_code, 0);

  const PackingState s1 = read_state(a.file("gas.h5"));
  const PackingState s2 = read_state(b.file("gas.h5"));
  const PackingState s3 = read_state(c.file("gas.h5"));
  ASSERT_EQ(s1.particles.size(), 150u);
  EXPECT_NEAR(volume_fraction(s1.particles, s1.box), 0.3, 1e-14);

  // Every dataset bit for bit.
  EXPECT_TRUE(bit_equal(s1.particles.id, s2.particles.id));
  EXPECT_TRUE(bit_equal(s1.particles.radius, s2.particles.radius));
  EXPECT_TRUE(bit_equal(s1.particles.mass, s2.particles.mass));
  EXPECT_TRUE(bit_equal(s1.particles.position, s2.particles.position));
  EXPECT_TRUE(bit_equal(s1.particles.velocity, s2.particles.velocity));
  EXPECT_TRUE(bit_equal(s1.box.lengths, s2.box.lengths));
  EXPECT_TRUE(bit_equal(s1.box.strain, s2.box.strain));
  EXPECT_EQ(s1.scene_yaml, s2.scene_yaml);
  EXPECT_EQ(s1.step, s2.step);
  EXPECT_EQ(s1.time, s2.time);
  // Provenance except the time of writing.
  EXPECT_EQ(s1.provenance.tool, "generate");
  EXPECT_EQ(s1.provenance.tool, s2.provenance.tool);
  EXPECT_EQ(s1.provenance.tool_version, s2.provenance.tool_version);
  EXPECT_EQ(s1.provenance.command_line, s2.provenance.command_line);
  EXPECT_EQ(s1.provenance.parent_sha256, s2.provenance.parent_sha256);
  EXPECT_TRUE(s1.provenance.parent_sha256.empty());  // no inputs without --scene
  EXPECT_FALSE(s1.provenance.created.empty());

  // Another seed: another gas of the same size and volume fraction.
  ASSERT_EQ(s3.particles.size(), 150u);
  EXPECT_FALSE(bit_equal(s1.particles.radius, s3.particles.radius));
  EXPECT_FALSE(bit_equal(s1.particles.position, s3.particles.position));
  EXPECT_FALSE(bit_equal(s1.particles.velocity, s3.particles.velocity));
  EXPECT_NEAR(volume_fraction(s3.particles, s3.box), 0.3, 1e-14);
}

struct BadOption {
  std::vector<std::string> args;
  std::string names;  // the option the message must name
  int exit_code;
};

// Every one a command-line error (exit 2), whether CLI11 or generate finds it (docs/errors.md).
TEST(GenerateTool, RefusesBadOptionsWithOneMessageAndNoOutput) {
  const std::vector<BadOption> cases{
      {{"--w", "0.5"}, "--w", 2},    // r_max < r_min
      {{"--w", "11"}, "--w", 2},     // outside 1..10
      {{"--nu", "0.9"}, "--nu", 2},  // not a gas
      {{"--nu", "0"}, "--nu", 2},
      {{"--n", "1"}, "--n", 2},  // N >= 2
      {{"--radius", "-1e-3"}, "--radius", 2},
      {{"--density", "0"}, "--density", 2},
      {{"--velocity", "-1"}, "--velocity", 2},
      {{"--bogus", "3"}, "--bogus", 2},  // unknown option: a usage error
      {{"--n", "ten"}, "--n", 2},        // not a number: a usage error
  };
  for (const BadOption& bad : cases) {
    ScratchDir dir;
    const std::string out = dir.file("gas.h5");
    std::vector<std::string> args{"--out", out};
    if (bad.args[0] != "--n") args.insert(args.end(), {"--n", "50"});
    args.insert(args.end(), bad.args.begin(), bad.args.end());
    const ToolResult r = run_tool("generate", args);
    const std::string label = bad.args[0] + " " + bad.args[1];
    EXPECT_EQ(r.exit_code, bad.exit_code) << label << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "generate: error: ")) << label << ": " << r.err;
    EXPECT_TRUE(contains(r.err, bad.names)) << label << ": " << r.err;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << label << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << label << ": " << r.out;
    EXPECT_FALSE(fs::exists(out)) << label;
    EXPECT_TRUE(fs::is_empty(dir.path())) << label << ": a temporary file was left";
  }
}

TEST(GenerateTool, MissingOutIsAUsageError) {
  const ToolResult r = run_tool("generate", {"--n", "50"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--out")) << r.err;
}

TEST(GenerateTool, NeverWritesOverItsSceneInput) {
  ScratchDir dir;
  const std::string scene = dir.file("scene.yaml");
  fs::copy_file(source_path("config/scenes/paper.yaml"), scene);
  const std::string before = file_bytes(scene);
  const ToolResult r = run_tool("generate", {"--n", "50", "--scene", scene, "--out", scene});
  EXPECT_EQ(r.exit_code, 2) << r.err;  // refused before the run (docs/errors.md, O5)
  EXPECT_TRUE(contains(r.err, "scene.yaml")) << r.err;
  EXPECT_TRUE(file_bytes(scene) == before);
  // The same through another spelling of the path.
  fs::create_directory(dir.path() / "sub");
  const std::string other = (dir.path() / "sub" / ".." / "scene.yaml").string();
  const ToolResult r2 = run_tool("generate", {"--n", "50", "--scene", scene, "--out", other});
  EXPECT_EQ(r2.exit_code, 2) << r2.err;
  EXPECT_TRUE(file_bytes(scene) == before);

  // With a distinct output the scene is stored and recorded as the input.
  const std::string out = dir.file("gas.h5");
  ASSERT_EQ(run_tool("generate", {"--n", "50", "--scene", scene, "--out", out}).exit_code, 0);
  const PackingState state = read_state(out);
  EXPECT_EQ(state.scene_yaml, before);
  ASSERT_EQ(state.provenance.parent_sha256.count(scene), 1u);
  EXPECT_EQ(state.provenance.parent_sha256.at(scene).size(), 64u);
}

}  // namespace
}  // namespace anisogran::testing
