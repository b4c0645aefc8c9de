// The probe tool on a small jammed packing made by generate and compress (N = 150, nu = 0.70):
// the documented columns of the sweep and moduli tables, the path series of load-unload probes,
// and clear errors with exit code 2 (bad option) or 1 (bad input file).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/series.hpp"
#include "support/registry_columns.hpp"
#include "support/test_support.hpp"

namespace anisogran::testing {
namespace {

class ProbeTool : public ::testing::Test {
 protected:
  // The first seed whose packing no 1e-6 moduli probe changes a contact of: the tests below
  // compare DEM and linear response in the elastic range, and whether a packing of 150
  // spheres is elastic at 1e-6 depends on its realization (docs/engine.md, "Skin: speed only").
  // Searched for once per ctest run (shared_inputs); the tests only read it.
  static void SetUpTestSuite() {
    dir_ = std::make_unique<ScratchDir>();
    state_ = (shared_inputs("probe_tool_state", find_elastic_packing) / "state.h5").string();
  }
  static void find_elastic_packing(const std::filesystem::path& folder) {
    const std::string found = (folder / "state.h5").string();
    for (int seed = 3; seed < 13; ++seed) {
      const ToolResult gas =
          run_tool("generate", {"--n", "150", "--nu", "0.3", "--seed", std::to_string(seed),
                                "--out", file("gas.h5"), "--quiet"});
      ASSERT_EQ(gas.exit_code, 0) << gas.err;
      const ToolResult jammed =
          run_tool("compress", {"--in", file("gas.h5"), "--nu", "0.70", "--rate", "1000", "--relax",
                                "--relax-method", "fire", "--out", found, "--quiet"});
      ASSERT_EQ(jammed.exit_code, 0) << jammed.err;
      const ToolResult moduli =
          run_tool("probe", {"--in", found, "--moduli", "--amplitude", "1e-6",
                             "--no-linear-response", "--out", file("elastic.h5"), "--quiet"});
      ASSERT_EQ(moduli.exit_code, 0) << moduli.err;
      if (read_series_hdf5(file("elastic.h5")).column(column::contacts_changed)[0] == 0.0) return;
      std::filesystem::remove(found);
      std::filesystem::remove(file("elastic.h5"));
    }
    FAIL() << "no packing of seeds 3-12 is elastic at 1e-6";
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::string state() { return state_; }
  static std::string file(const std::string& name) { return dir_->file(name); }

  static std::unique_ptr<ScratchDir> dir_;
  static std::string state_;
};

std::unique_ptr<ScratchDir> ProbeTool::dir_;
std::string ProbeTool::state_;

const std::vector<std::string> kReferenceColumns{
    column::deviatoric_strain, column::volume_fraction, column::isotropic_fabric,
    column::deviatoric_fabric, column::scaled_pressure, column::scaled_deviatoric_stress};

TEST_F(ProbeTool, SweepWritesOneRowPerAmplitudeAndSign) {
  const ToolResult r =
      run_tool("probe", {"--in", state(), "--mode", "isotropic", "--amplitudes", "1e-6,2e-6",
                         "--signs", "+,-", "--out", file("sweep.h5"), "--csv", file("sweep.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(file("sweep.csv")));
  const Series s = read_series_hdf5(file("sweep.h5"));
  expect_registry_columns(s, "sweep.h5");
  ASSERT_EQ(s.rows(), 4u);
  for (const auto& name : kReferenceColumns) EXPECT_TRUE(s.has_column(name)) << name;
  for (const Column& name :
       {column::amplitude, column::sign, column::applied_strain, column::delta_scaled_pressure,
        column::delta_scaled_deviatoric_stress, column::delta_isotropic_fabric,
        column::delta_deviatoric_fabric, column::delta_corrected_coordination_number,
        column::delta_reduced_coordination_number, column::contacts_changed, column::relax_steps})
    EXPECT_TRUE(s.has_column(name)) << name;
  EXPECT_EQ(s.attributes.at("mode"), "isotropic");
  // Exact numbers (docs/errors.md, C8): probe's default tolerances, not "0.000000".
  EXPECT_EQ(s.attributes.at("kinetic_tolerance"), "1e-12");
  EXPECT_EQ(s.attributes.at("force_tolerance"), "1e-09");
  EXPECT_NEAR(s.column(column::volume_fraction)[0], 0.70, 1e-12);
  const auto& applied = s.column(column::applied_strain);
  EXPECT_EQ(applied, (std::vector<double>{1e-6, -1e-6, 2e-6, -2e-6}));
  // An elastic, odd response: delta P* / (3 delta eps_v) is the same B for every row.
  const auto& dp = s.column(column::delta_scaled_pressure);
  const double bulk = dp[0] / applied[0];
  EXPECT_GT(bulk, 0.0);
  for (std::size_t k = 0; k < s.rows(); ++k) EXPECT_NEAR(dp[k] / applied[k], bulk, 1e-3 * bulk);
}

TEST_F(ProbeTool, ModuliRowHasDemAndLinearResponseSideBySide) {
  const ToolResult r = run_tool(
      "probe", {"--in", state(), "--moduli", "--amplitude", "1e-6", "--out", file("moduli.h5")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("linear response"), std::string::npos) << r.err;  // the cost report
  const Series s = read_series_hdf5(file("moduli.h5"));
  expect_registry_columns(s, "moduli.h5");
  ASSERT_EQ(s.rows(), 1u);
  for (const auto& name : kReferenceColumns) EXPECT_TRUE(s.has_column(name)) << name;
  const double bulk = s.column(column::linear_response_bulk_modulus)[0];
  EXPECT_GT(bulk, 0.0);
  for (std::size_t k = 0; k < column::set::modulus.size(); ++k) {
    const Column name = column::set::modulus[k];
    EXPECT_NEAR(s.column(name)[0], s.column(column::family::linear_response_modulus[k])[0],
                1e-3 * bulk)
        << name;
    EXPECT_TRUE(s.has_column(column::family::modulus_plus[k]) &&
                s.has_column(column::family::modulus_minus[k]))
        << name;
  }
  EXPECT_EQ(s.column(column::contacts_changed)[0], 0.0);
}

TEST_F(ProbeTool, LoadUnloadWritesResidualsAndThePathSeries) {
  const ToolResult r = run_tool(
      "probe", {"--in", state(), "--mode", "deviatoric", "--amplitudes", "1e-6", "--load-unload",
                "--probe-steps", "200", "--out", file("elas.h5"), "--series", file("path.h5")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Series table = read_series_hdf5(file("elas.h5"));
  expect_registry_columns(table, "elas.h5");
  ASSERT_EQ(table.rows(), 1u);
  EXPECT_EQ(table.column(column::strain_steps)[0], 200.0);
  EXPECT_LT(std::abs(table.column(column::residual_scaled_deviatoric_stress)[0]),
            1e-2 * std::abs(table.column(column::delta_scaled_deviatoric_stress)[0]));
  const Series path = read_series_hdf5(file("path.h5"));
  expect_registry_columns(path, "path.h5");
  for (const Column& name : {column::half, column::applied_strain, column::relaxed,
                             column::scaled_pressure, column::scaled_deviatoric_stress})
    EXPECT_TRUE(path.has_column(name)) << name;
  EXPECT_EQ(path.column(column::half).back(), 1.0);
}

void expect_refused(const std::vector<std::string>& args, int code, const std::string& fragment) {
  const ToolResult r = run_tool("probe", args);
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << "'" << fragment << "' not in " << r.err;
}

TEST_F(ProbeTool, RefusesBadOptionsClearly) {
  const std::string out = file("refused.h5");
  expect_refused({"--in", state(), "--mode", "shear", "--amplitudes", "1e-6", "--out", out}, 2,
                 "--mode");
  expect_refused(
      {"--in", state(), "--mode", "isotropic", "--amplitudes", "1e-6,-1e-6", "--out", out}, 2,
      "--amplitudes");
  expect_refused({"--in", state(), "--mode", "isotropic", "--amplitudes", "0", "--out", out}, 2,
                 "--amplitudes");
  expect_refused({"--in", state(), "--mode", "isotropic", "--amplitudes", "1e-6", "--signs", "+,x",
                  "--out", out},
                 2, "--signs");
  expect_refused({"--mode", "isotropic", "--amplitudes", "1e-6", "--out", out}, 2, "--in");
  expect_refused({"--in", state(), "--out", out}, 2, "--mode and --amplitudes");
  expect_refused({"--in", state(), "--moduli", "--out", out}, 2, "--amplitude");
  expect_refused(
      {"--in", state(), "--moduli", "--amplitude", "1e-6", "--mode", "isotropic", "--out", out}, 2,
      "--mode");
  expect_refused(
      {"--in", file("missing.h5"), "--mode", "isotropic", "--amplitudes", "1e-6", "--out", out}, 2,
      "missing.h5");  // a missing input is a command-line error (docs/errors.md, C3)
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace anisogran::testing
