// The compress tool: gas -> jammed packing (exact target, the loading branch, the jamming
// transition in P* and C*, relaxed snapshots), decompression (the unloading branch), and the
// requests it refuses without writing anything.
#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

#include "core/provenance.hpp"
#include "core/series.hpp"
#include "core/state_io.hpp"
#include "measures/measure.hpp"
#include "measures/packing.hpp"
#include "support/registry_columns.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

double nu_of(const std::string& path) {
  const PackingState s = read_state(path);
  return volume_fraction(s.particles, s.box);
}

// N = 200, w = 3, from nu = 0.3 to 0.70 at 1000/s, FIRE-relaxed snapshots at 0.66 and 0.68 and
// at the end. This small packing jams near nu ~ 0.64-0.65.
TEST(CompressTool, GasToJammedPackingWithSnapshots) {
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5"), out = dir.file("nu070.h5");
  const std::string series_path = dir.file("series.h5"), csv = dir.file("series.csv");
  const std::string s066 = dir.file("s066.h5"), s068 = dir.file("s068.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 200, 3.0, 0.3, 1));
  const ToolResult r =
      run_ok("compress", {"--in",         gas,          "--nu",           "0.70",     "--rate",
                          "1000",         "--relax",    "--relax-method", "fire",     "--snapshot",
                          "0.68=" + s068, "--snapshot", "0.66=" + s066,   "--series", series_path,
                          "--csv",        csv,          "--out",          out,        "--quiet"});
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(r.err.empty()) << "--quiet: " << r.err;

  // The final state: exactly at the target, same particles, relaxed, with provenance.
  const PackingState initial = read_state(gas);
  const PackingState final_state = read_state(out);
  EXPECT_NEAR(volume_fraction(final_state.particles, final_state.box), 0.70, 1e-12);
  EXPECT_EQ(final_state.particles.id, initial.particles.id);
  EXPECT_EQ(final_state.particles.radius, initial.particles.radius);
  EXPECT_GT(final_state.step, 0);
  EXPECT_EQ(final_state.provenance.tool, "compress");
  EXPECT_EQ(final_state.provenance.parent_sha256.at(gas), sha256_file(gas));
  // Isotropic: every axis strained alike, and by ln(0.70 / 0.3) / 3.
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(final_state.box.strain[a], std::log(0.70 / 0.3) / 3.0, 1e-12);
  const auto m_final = measure_file(out);
  ASSERT_FALSE(m_final.empty());
  EXPECT_GT(m_final.at(column::elastic_energy), 0.0);
  EXPECT_LT(m_final.at(column::kinetic_energy) / m_final.at(column::elastic_energy), 1e-8);

  // The series: the loading branch, measure's columns plus "relaxed".
  const Series series = read_series_hdf5(series_path);
  expect_registry_columns(series, series_path);
  EXPECT_EQ(series.attributes.at("branch"), "loading");
  const auto columns = measurement_columns();
  ASSERT_EQ(series.names.size(), columns.size() + 1);
  for (std::size_t c = 0; c < columns.size(); ++c) EXPECT_EQ(series.names[c], columns[c]);
  EXPECT_EQ(series.names.back(), column::relaxed);
  ASSERT_GT(series.rows(), 100u);
  EXPECT_EQ(lines_of(file_bytes(csv)).size(), series.rows() + 1);

  const auto& nu = series.column(column::volume_fraction);
  const auto& p = series.column(column::scaled_pressure);
  const auto& c_star = series.column(column::corrected_coordination_number);
  const auto& relaxed = series.column(column::relaxed);
  EXPECT_NEAR(nu.front(), 0.3, 1e-12);
  EXPECT_NEAR(nu.back(), 0.70, 1e-12);
  for (std::size_t i = 1; i < nu.size(); ++i) EXPECT_GE(nu[i], nu[i - 1] - 1e-15) << "row " << i;
  // One relaxed row per snapshot and one at the end, at their volume fractions.
  std::vector<double> relaxed_nu;
  for (std::size_t i = 0; i < nu.size(); ++i)
    if (relaxed[i] == 1.0) relaxed_nu.push_back(nu[i]);
  ASSERT_EQ(relaxed_nu.size(), 3u);
  EXPECT_NEAR(relaxed_nu[0], 0.66, 1e-12);
  EXPECT_NEAR(relaxed_nu[1], 0.68, 1e-12);
  EXPECT_NEAR(relaxed_nu[2], 0.70, 1e-12);

  // The jamming transition: P* ~ 0 in the gas, positive at 0.70; C* where the pressure sets in
  // is near isostatic 6 (small N: 5 to 7.5).
  double gas_pressure = 0, onset_c_star = 0;
  int onset_rows = 0;
  for (std::size_t i = 0; i < nu.size(); ++i) {
    if (nu[i] < 0.5) gas_pressure = std::max(gas_pressure, p[i]);
    if (nu[i] < 0.66 && relaxed[i] == 0.0 && p[i] >= 5e-4 && p[i] <= 5e-3) {
      onset_c_star += c_star[i];
      ++onset_rows;
    }
  }
  EXPECT_LT(gas_pressure, 1e-4);
  EXPECT_GT(p.back(), 0.01);
  ASSERT_GT(onset_rows, 0);
  onset_c_star /= onset_rows;
  EXPECT_GT(onset_c_star, 5.0);
  EXPECT_LT(onset_c_star, 7.5);
  EXPECT_GT(c_star.back(), 6.0);  // above jamming, hyperstatic

  // Snapshots: at their nu, relaxed, in travel order.
  const PackingState a = read_state(s066), b = read_state(s068);
  EXPECT_NEAR(volume_fraction(a.particles, a.box), 0.66, 1e-12);
  EXPECT_NEAR(volume_fraction(b.particles, b.box), 0.68, 1e-12);
  EXPECT_LT(a.step, b.step);
  EXPECT_LT(b.step, final_state.step);
  EXPECT_EQ(a.provenance.tool, "compress");
  for (const std::string& path : {s066, s068}) {
    const auto m = measure_file(path);
    ASSERT_FALSE(m.empty());
    EXPECT_GT(m.at(column::scaled_pressure), 0.0) << path;
    EXPECT_LT(m.at(column::kinetic_energy) / m.at(column::elastic_energy), 1e-8) << path;
  }
}

// Unjammed and cheap: gas 0.3 -> 0.5 -> 0.4 without relaxation (the decompression snapshot
// runs a short, capped relaxation: plumbing only).
TEST(CompressTool, DecompressionIsTheUnloadingBranch) {
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5"), dense = dir.file("nu05.h5");
  const std::string loose = dir.file("nu04.h5"), series_path = dir.file("unload.h5");
  const std::string snapshot = dir.file("s045.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 100, 2.0, 0.3, 3));
  run_ok("compress", {"--in", gas, "--nu", "0.5", "--rate", "5000", "--out", dense, "--quiet"});
  run_ok("compress",
         {"--in", dense, "--nu", "0.4", "--rate", "5000", "--series", series_path, "--snapshot",
          "0.45=" + snapshot, "--max-relax-steps", "200", "--out", loose, "--quiet"});
  EXPECT_NEAR(nu_of(dense), 0.5, 1e-12);
  EXPECT_NEAR(nu_of(loose), 0.4, 1e-12);
  EXPECT_NEAR(nu_of(snapshot), 0.45, 1e-12);
  const Series series = read_series_hdf5(series_path);
  EXPECT_EQ(series.attributes.at("branch"), "unloading");
  const auto& nu = series.column(column::volume_fraction);
  EXPECT_NEAR(nu.front(), 0.5, 1e-12);
  EXPECT_NEAR(nu.back(), 0.4, 1e-12);
  for (std::size_t i = 1; i < nu.size(); ++i) EXPECT_LE(nu[i], nu[i - 1] + 1e-15) << "row " << i;
  const PackingState state = read_state(loose);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(state.box.strain[a], std::log(0.4 / 0.3) / 3.0, 1e-12);
}

struct Refused {
  std::vector<std::string> args;
  std::string message;  // a fragment of the error
  int exit_code = 1;    // 2: judged from the command line alone (docs/errors.md)
};

TEST(CompressTool, RefusesRequestsItCannotMeetAndWritesNothing) {
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 50, 3.0, 0.3, 1));
  const std::string out = dir.file("out.h5"), series = dir.file("s.h5");
  const std::string snap = dir.file("snap.h5"), snap2 = dir.file("snap2.h5");
  const std::vector<Refused> cases{
      {{"--nu", "0.5", "--snapshot", "0.6=" + snap}, "--snapshot at nu = 0.6"},  // past target
      {{"--nu", "0.5", "--snapshot", "0.2=" + snap}, "--snapshot at nu = 0.2"},  // before start
      {{"--nu", "0.5", "--snapshot", "0.5=" + snap}, "--snapshot at nu = 0.5"},  // the target
      {{"--nu", "0.2", "--snapshot", "0.25=" + snap, "--snapshot", "0.35=" + snap2},
       "--snapshot at nu = 0.35"},  // unloading
      {{"--nu", "0.5", "--snapshot", "0.4"}, "expected VALUE=FILE", 2},
      {{"--nu", "0.5", "--snapshot", "x=" + snap}, "'x' is not a finite number", 2},
      {{"--nu", "1.5"}, "--nu: expected a volume fraction in (0, 1), got '1.5'", 2},
      {{"--nu", "0"}, "--nu: expected a volume fraction in (0, 1), got '0'", 2},
      {{"--nu", "0.5", "--rate", "0"}, "--rate: expected a number > 0, got '0'", 2},
      {{"--nu", "0.5", "--rate", "-5"}, "--rate: expected a number > 0, got '-5'", 2},
      {{"--nu", "0.5", "--snapshot", "0.4=" + snap, "--snapshot", "0.45=" + snap}, "same file", 2},
  };
  for (const Refused& refused : cases) {
    std::vector<std::string> args{"--in", gas, "--out", out, "--series", series};
    args.insert(args.end(), refused.args.begin(), refused.args.end());
    std::string label;
    for (const auto& word : refused.args) label += word + " ";
    const ToolResult r = run_tool("compress", args);
    EXPECT_EQ(r.exit_code, refused.exit_code) << label << r.err;
    EXPECT_TRUE(contains(r.err, "compress: error: ")) << label << r.err;
    EXPECT_TRUE(contains(r.err, refused.message)) << label << r.err;
    EXPECT_FALSE(fs::exists(out)) << label;
    EXPECT_FALSE(fs::exists(series)) << label;
    EXPECT_FALSE(fs::exists(snap)) << label;
  }
  // Usage errors: no target, an unknown relaxation method.
  ToolResult r = run_tool("compress", {"--in", gas, "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--nu")) << r.err;
  r = run_tool("compress", {"--in", gas, "--out", out, "--nu", "0.5", "--relax-method", "slow"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--relax-method")) << r.err;
  EXPECT_FALSE(fs::exists(out));

  // Never over the input, whichever output names it; refused before the run (exit 2).
  const std::string before = file_bytes(gas);
  for (const std::vector<std::string>& output : {std::vector<std::string>{"--out", gas},
                                                 {"--out", out, "--series", gas},
                                                 {"--out", out, "--csv", gas},
                                                 {"--out", out, "--snapshot", "0.4=" + gas}}) {
    std::vector<std::string> args{"--in", gas, "--nu", "0.5", "--rate", "5000"};
    args.insert(args.end(), output.begin(), output.end());
    r = run_tool("compress", args);
    EXPECT_EQ(r.exit_code, 2) << output[output.size() - 2];
    EXPECT_TRUE(contains(r.err, gas)) << r.err;
    EXPECT_TRUE(file_bytes(gas) == before) << output[output.size() - 2];
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
}  // namespace anisogran::testing
