// The relax tool on a compressed (jammed, unrelaxed) packing: both methods reach the criterion
// and report it; a step limit is reported, and is a failure with --require-equilibrium.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "core/state_io.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

// "relax: fire: equilibrium after 6000 steps (E_kin/E_el = 2e-21, max|f|/<f> = 1e-09)"
struct Report {
  std::string method, outcome;
  long steps = -1;
  double kinetic_ratio = -1, force_ratio = -1;
};

Report parse_report(const std::string& out) {
  static const std::regex line(
      R"(relax: (\w+): (equilibrium|step limit reached) after (\d+) steps \(E_kin/E_el = ([^,]+), max\|f\|/<f> = ([^)]+)\))");
  std::smatch match;
  Report report;
  if (std::regex_search(out, match, line)) {
    report.method = match[1];
    report.outcome = match[2];
    report.steps = std::stol(match[3]);
    report.kinetic_ratio = std::stod(match[4]);
    report.force_ratio = std::stod(match[5]);
  }
  return report;
}

class RelaxTool : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(make_compressed(dir.file("c"), compressed, 150, 0.70, false));
  }
  ScratchDir dir;
  const std::string compressed = dir.file("compressed.h5");
};

void expect_relaxed(const std::string& path, const std::string& input, double kinetic_tolerance,
                    double force_tolerance, const Report& report) {
  const PackingState in = read_state(input), out = read_state(path);
  // The box is held and the particles are the same ones.
  EXPECT_EQ(out.box.lengths, in.box.lengths);
  EXPECT_EQ(out.box.strain, in.box.strain);
  EXPECT_EQ(out.particles.id, in.particles.id);
  EXPECT_EQ(out.particles.radius, in.particles.radius);
  EXPECT_EQ(out.step, in.step + report.steps);
  EXPECT_EQ(out.provenance.tool, "relax");
  // The run record carries the printed outcome: steps and residuals of the relaxed state.
  const auto& record = out.provenance.run_record;
  ASSERT_EQ(record.count(column::relax_steps), 1u);
  EXPECT_EQ(record.at(column::relax_steps), static_cast<double>(report.steps));
  EXPECT_EQ(record.at("relax_equilibrium"), report.outcome == "equilibrium" ? 1.0 : 0.0);
  EXPECT_NEAR(record.at("relax_kinetic_ratio"), report.kinetic_ratio,
              1e-5 * report.kinetic_ratio + 1e-300);
  EXPECT_NEAR(record.at("relax_force_ratio"), report.force_ratio, 1e-5 * report.force_ratio);
  // Measured independently: below the tolerance, and equal to the reported ratio.
  const auto m = measure_file(path);
  ASSERT_FALSE(m.empty());
  ASSERT_GT(m.at(column::elastic_energy), 0.0);
  const double ratio = m.at(column::kinetic_energy) / m.at(column::elastic_energy);
  EXPECT_LT(ratio, kinetic_tolerance);
  EXPECT_NEAR(ratio, report.kinetic_ratio, 1e-5 * report.kinetic_ratio + 1e-300);
  EXPECT_LT(report.force_ratio, force_tolerance);
  EXPECT_GT(m.at(column::scaled_pressure), 0.0);
}

TEST_F(RelaxTool, DampedDynamicsReachesEquilibriumAndSaysSo) {
  const auto m0 = measure_file(compressed);
  ASSERT_FALSE(m0.empty());
  ASSERT_GT(m0.at(column::kinetic_energy) / m0.at(column::elastic_energy), 1e-6)
      << "input already relaxed";

  const std::string out = dir.file("relaxed.h5");
  // Without --quiet: the report line is on stdout (--quiet silences it, docs/errors.md C7).
  const ToolResult r = run_ok("relax", {"--in", compressed, "--out", out});
  const Report report = parse_report(r.out);
  EXPECT_EQ(report.method, "damped") << r.out;
  EXPECT_EQ(report.outcome, "equilibrium") << r.out;
  EXPECT_GT(report.steps, 0);
  EXPECT_EQ(report.steps % 1000, 0) << "checked every --check-interval (1000) steps";
  expect_relaxed(out, compressed, 1e-8, 1e-4, report);
}

TEST_F(RelaxTool, FireReachesTighterTolerances) {
  const std::string out = dir.file("relaxed.h5");
  const ToolResult r = run_ok(
      "relax", {"--in", compressed, "--out", out, "--relax-method", "fire", "--kinetic-tolerance",
                "1e-12", "--force-tolerance", "1e-6", "--check-interval", "200"});
  const Report report = parse_report(r.out);
  EXPECT_EQ(report.method, "fire") << r.out;
  EXPECT_EQ(report.outcome, "equilibrium") << r.out;
  EXPECT_EQ(report.steps % 200, 0);
  expect_relaxed(out, compressed, 1e-12, 1e-6, report);
}

TEST_F(RelaxTool, StepLimitIsReportedAndFailsWhenEquilibriumIsRequired) {
  const std::string out = dir.file("relaxed.h5");
  ToolResult r = run_tool("relax", {"--in", compressed, "--out", out, "--max-relax-steps", "10",
                                    "--check-interval", "5", "--require-equilibrium"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "relax: error: ")) << r.err;
  EXPECT_TRUE(contains(r.err, compressed)) << r.err;
  EXPECT_TRUE(contains(r.err, "no equilibrium")) << r.err;
  EXPECT_TRUE(contains(r.err, "step limit reached after 10 steps")) << r.err;
  EXPECT_FALSE(fs::exists(out));

  // Without --require-equilibrium the state after the limit is written, and the report says so.
  r = run_ok("relax", {"--in", compressed, "--out", out, "--max-relax-steps", "10"});
  const Report report = parse_report(r.out);
  EXPECT_EQ(report.outcome, "step limit reached") << r.out;
  EXPECT_EQ(report.steps, 10);
  EXPECT_GT(report.kinetic_ratio, 1e-8);
  EXPECT_EQ(read_state(out).step, read_state(compressed).step + 10);
}

// --perturb-velocities: the same seed gives the same relaxed state, another seed another one, and
// the output's provenance records the command line that made it. The input is not modified.
TEST_F(RelaxTool, PerturbedStartsAreReproducibleBySeed) {
  const std::string before = file_bytes(compressed);
  const auto relaxed = [&](const std::string& name, const std::string& seed) {
    const std::string out = dir.file(name + ".h5");
    const ToolResult r =
        run_tool("relax", {"--in", compressed, "--out", out, "--quiet", "--perturb-velocities",
                           "1e-12", "--perturb-seed", seed});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_state(out);
  };
  const PackingState a = relaxed("a", "1"), b = relaxed("b", "1"), c = relaxed("c", "2");
  EXPECT_TRUE(a.particles.position == b.particles.position);
  EXPECT_FALSE(a.particles.position == c.particles.position);
  EXPECT_TRUE(contains(a.provenance.command_line, "--perturb-seed 1")) << a.provenance.command_line;
  EXPECT_TRUE(file_bytes(compressed) == before);
}

TEST_F(RelaxTool, BadOptionsAndOwnInput) {
  const std::string out = dir.file("relaxed.h5");
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--relax-method", "newton"},
                                              {"--kinetic-tolerance", "-1"},
                                              {"--max-relax-steps", "0"},
                                              {"--check-interval", "0"},
                                              {"--relax-time-step-fraction", "0.3"},
                                              {"--perturb-velocities", "-1e-12"}}) {
    std::vector<std::string> args{"--in", compressed, "--out", out};
    args.insert(args.end(), bad.begin(), bad.end());
    const ToolResult r = run_tool("relax", args);
    EXPECT_EQ(r.exit_code, 2) << bad[0] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, bad[0])) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  const std::string before = file_bytes(compressed);
  const ToolResult r =
      run_tool("relax", {"--in", compressed, "--out", compressed, "--max-relax-steps", "10"});
  EXPECT_EQ(r.exit_code, 2);  // refused before the run (docs/errors.md, O5)
  EXPECT_TRUE(file_bytes(compressed) == before);
}

}  // namespace
}  // namespace anisogran::testing
