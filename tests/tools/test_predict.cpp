// The predict tool on parameters from fit: the cyclic path, both ways of giving
// the initial state, and errors for bad paths and inputs (no output written).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/series.hpp"
#include "model/relations.hpp"
#include "support/registry_columns.hpp"
#include "tools/model_tool_inputs.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

class PredictTool : public ::testing::Test {
 protected:
  void SetUp() override {
    const ModelToolInputs inputs(dir);
    const ToolResult r = run_tool("fit", inputs.fit_arguments(params));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const SyntheticTruth truth;
    fabric = model::isotropic_fabric(truth.compression, 0.711);
    pressure = model::compression_pressure(truth.bulk, fabric, 0.711);
  }
  std::vector<std::string> initial() const {
    return {"--initial-pressure",          std::to_string(pressure),
            "--initial-deviatoric-stress", "0",
            "--initial-deviatoric-fabric", "0",
            "--isotropic-fabric",          std::to_string(fabric),
            "--volume-fraction",           "0.711"};
  }
  std::vector<std::string> args(const std::vector<std::string>& start, const std::string& path,
                                const std::string& out) const {
    std::vector<std::string> a{"--params", params,  "--path", path,     "--steps-per-unit-strain",
                               "100",      "--out", out,      "--quiet"};
    a.insert(a.end(), start.begin(), start.end());
    return a;
  }

  ScratchDir dir;
  std::string params = dir.file("params.yaml");
  double fabric = 0, pressure = 0;
};

TEST_F(PredictTool, CyclicShearFromGivenState) {
  auto a = args(initial(), "dev:+0.4,dev:-0.8,dev:+0.4", dir.file("cycle.h5"));
  a.push_back("--csv");
  a.push_back(dir.file("cycle.csv"));
  const ToolResult r = run_tool("predict", a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Series s = read_series_hdf5(dir.file("cycle.h5"));
  expect_registry_columns(s, "cycle.h5");
  EXPECT_TRUE(fs::exists(dir.file("cycle.csv")));
  ASSERT_EQ(s.rows(), 161u);
  const auto& strain = s.column(column::deviatoric_strain);
  const auto& ratio = s.column(column::stress_ratio);
  const auto& fdev = s.column(column::deviatoric_fabric);
  EXPECT_NEAR(strain[40], 0.4, 1e-12);
  EXPECT_NEAR(strain[120], -0.4, 1e-12);
  EXPECT_NEAR(strain.back(), 0.0, 1e-12);
  // The nu-relations fitted from the synthetic data give the paper's values at 0.711.
  EXPECT_NEAR(ratio[40], 0.167, 0.005);
  EXPECT_NEAR(fdev[40], 0.124, 0.005);
  EXPECT_NEAR(ratio[120], -0.167, 0.005);
  EXPECT_NEAR(fdev[120], -0.124, 0.005);
  for (const Column& column :
       {column::scaled_pressure, column::scaled_deviatoric_stress, column::isotropic_fabric,
        column::volume_fraction, column::bulk_modulus, column::first_anisotropy_modulus,
        column::second_anisotropy_modulus, column::octahedral_shear_modulus})
    EXPECT_TRUE(s.has_column(column)) << column;
}

TEST_F(PredictTool, MeasuredStateGivesTheSameResult) {
  Series state;
  for (const Column& name :
       {column::scaled_pressure, column::scaled_deviatoric_stress, column::deviatoric_fabric,
        column::isotropic_fabric, column::volume_fraction})
    state.add_column(name, "1");
  state.append_row(
      {std::stod(std::to_string(pressure)), 0, 0, std::stod(std::to_string(fabric)), 0.711});
  write_series_hdf5(dir.file("state.h5"), state,
                    Provenance{"test", "0", "test", "2024-01-01T00:00:00Z", {}, {}});
  ASSERT_EQ(run_tool("predict", args({"--in", dir.file("state.h5")}, "dev:+0.2", dir.file("a.h5")))
                .exit_code,
            0);
  ASSERT_EQ(run_tool("predict", args(initial(), "dev:+0.2", dir.file("b.h5"))).exit_code, 0);
  const Series a = read_series_hdf5(dir.file("a.h5")), b = read_series_hdf5(dir.file("b.h5"));
  EXPECT_EQ(a.column(column::scaled_deviatoric_stress), b.column(column::scaled_deviatoric_stress));

  state.append_row({pressure, 0, 0, fabric, 0.711});
  write_series_hdf5(dir.file("two.h5"), state,
                    Provenance{"test", "0", "test", "2024-01-01T00:00:00Z", {}, {}});
  const ToolResult two =
      run_tool("predict", args({"--in", dir.file("two.h5")}, "dev:+0.2", dir.file("c.h5")));
  EXPECT_EQ(two.exit_code, 1);
  EXPECT_NE(two.err.find("2 rows, expected one"), std::string::npos) << two.err;
  EXPECT_FALSE(fs::exists(dir.file("c.h5")));

  set_unit(state, column::scaled_pressure, "Pa");
  state.columns[0].resize(1);
  for (auto& c : state.columns) c.resize(1);
  write_series_hdf5(dir.file("pa.h5"), state,
                    Provenance{"test", "0", "test", "2024-01-01T00:00:00Z", {}, {}});
  const ToolResult pa =
      run_tool("predict", args({"--in", dir.file("pa.h5")}, "dev:+0.2", dir.file("d.h5")));
  EXPECT_EQ(pa.exit_code, 1);
  EXPECT_NE(pa.err.find("unit 'Pa'"), std::string::npos) << pa.err;
  EXPECT_FALSE(fs::exists(dir.file("d.h5")));
}

TEST_F(PredictTool, BadPathIsAnError) {
  for (const std::string path : {"dev:+0.4,shear:1", "dev:", "dev:0.4,"}) {
    const ToolResult r = run_tool("predict", args(initial(), path, dir.file("x.h5")));
    EXPECT_EQ(r.exit_code, 2) << path;  // a command-line value (docs/errors.md, C2)
    EXPECT_NE(r.err.find("--path"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("x.h5")));
  }
}

TEST_F(PredictTool, InitialStateOptionsAreCheckedAtParse) {
  auto partial = initial();
  partial.resize(8);  // no --volume-fraction
  EXPECT_EQ(run_tool("predict", args(partial, "dev:0.1", dir.file("x.h5"))).exit_code, 2);
  auto both = initial();
  both.push_back("--in");
  both.push_back(params);
  EXPECT_EQ(run_tool("predict", args(both, "dev:0.1", dir.file("x.h5"))).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir.file("x.h5")));
}

TEST_F(PredictTool, OverridesAndMissingParameters) {
  auto a = args(initial(), "dev:0.1", dir.file("o.h5"));
  for (const char* extra : {"--sdev-max", "0.2", "--fdev-max", "0.1", "--beta-f", "30"})
    a.push_back(extra);
  ASSERT_EQ(run_tool("predict", a).exit_code, 0);
  EXPECT_EQ(read_series_hdf5(dir.file("o.h5")).attributes.at("beta_F"), "30");

  const ModelToolInputs inputs(dir);
  ASSERT_EQ(
      run_tool("fit", {"--shear", inputs.shear[0], "--out", dir.file("shear_only.yaml")}).exit_code,
      0);
  auto b = args(initial(), "dev:0.1", dir.file("m.h5"));
  b[1] = dir.file("shear_only.yaml");
  const ToolResult r = run_tool("predict", b);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bulk modulus Eq. (B)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("m.h5")));
}

// States for --moduli-at: one column per name, one row per entry of rows.
void write_states(const std::string& path, const std::vector<std::string>& names,
                  const std::vector<std::vector<double>>& rows) {
  Series states;
  for (const auto& name : names) states.add_column(name, "1");
  for (const auto& row : rows) states.append_row(row);
  write_series_hdf5(path, states, Provenance{"test", "0", "test", "2024-01-01T00:00:00Z", {}, {}});
}

TEST_F(PredictTool, ModuliAtStatesWithThePaperTableEqualTheHandValues) {
  const std::string states = dir.file("states.h5");
  write_states(
      states,
      {column::volume_fraction, column::isotropic_fabric, column::isotropic_fabric_log_slope,
       column::deviatoric_fabric, column::scaled_deviatoric_stress},
      {{0.706, 5.0, 3.0, 0.05, 0.02}, {0.8, 6.5, 1.5, 0.0, 0.0}});
  const ToolResult r = run_tool("predict", {"--paper-table", "--moduli-at", states, "--out",
                                            dir.file("m.h5"), "--csv", dir.file("m.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.file("m.csv")));
  const Series m = read_series_hdf5(dir.file("m.h5"));
  expect_registry_columns(m, "m.h5");
  ASSERT_EQ(m.rows(), 2u);
  EXPECT_EQ(m.column(column::volume_fraction)[1], 0.8);  // the states are passed through
  // Table moduli_param: p0 = 0.0425, gamma_p = 0.2, nu_c = 0.658, g3 = 1.22; a_I = a_II = 1;
  // (G/B)_max = 0.51, F_v^min = 4.2, F_v^alpha = 1.9, g_I = 130.
  const double x = std::log(0.706 / 0.658);
  const double bulk = 0.0425 * 5.0 / (1.22 * 0.658) * (1 - 0.4 * x + x * (1 - 0.2 * x) * 3.0);
  const double initial_ratio = 0.51 * (1 - std::exp(-(5.0 - 4.2) / 1.9));
  EXPECT_NEAR(m.column(column::model_bulk_modulus)[0], bulk, 1e-14);
  EXPECT_NEAR(m.column(column::model_first_anisotropy_ratio)[0], 0.05, 1e-15);
  EXPECT_NEAR(m.column(column::model_second_anisotropy_ratio)[0], 0.05, 1e-15);
  EXPECT_NEAR(m.column(column::model_initial_shear_to_bulk_ratio)[0], initial_ratio, 1e-15);
  EXPECT_NEAR(m.column(column::model_shear_to_bulk_ratio)[0], initial_ratio - 130 * 0.02 * 0.05,
              1e-14);
  // Without anisotropy the shear ratio is the initial one.
  EXPECT_EQ(m.column(column::model_shear_to_bulk_ratio)[1],
            m.column(column::model_initial_shear_to_bulk_ratio)[1]);
}

TEST_F(PredictTool, ModuliAtStatesEvaluateOnlyWhatColumnsAndParametersGive) {
  const std::string states = dir.file("fabric_only.h5");
  write_states(states, {column::isotropic_fabric}, {{4.5}, {5.5}});
  ASSERT_EQ(run_tool("predict", {"--params", params, "--moduli-at", states, "--out",
                                 dir.file("f.h5"), "--quiet"})
                .exit_code,
            0);
  const Series f = read_series_hdf5(dir.file("f.h5"));
  EXPECT_EQ(f.names, (std::vector<std::string>{column::isotropic_fabric,
                                               column::model_initial_shear_to_bulk_ratio}));
  EXPECT_LT(f.column(column::model_initial_shear_to_bulk_ratio)[0],
            f.column(column::model_initial_shear_to_bulk_ratio)[1]);

  const std::string strain_only = dir.file("strain_only.h5");
  write_states(strain_only, {column::deviatoric_strain}, {{0.1}});
  const ToolResult none = run_tool(
      "predict", {"--params", params, "--moduli-at", strain_only, "--out", dir.file("n.h5")});
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no relation can be evaluated"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find(strain_only), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir.file("n.h5")));

  const std::string negative = dir.file("negative.h5");
  write_states(negative, {column::isotropic_fabric}, {{4.5}, {-1.0}});
  const ToolResult bad =
      run_tool("predict", {"--paper-table", "--moduli-at", negative, "--out", dir.file("b.h5")});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(
      bad.err.find("'" + std::string(column::isotropic_fabric) + "' row 1 is -1 (expected > 0)"),
      std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir.file("b.h5")));
}

TEST_F(PredictTool, ModuliAtExcludesAPathAndNeedsParameters) {
  const std::string states = dir.file("states.h5");
  write_states(states, {column::isotropic_fabric}, {{5.0}});
  EXPECT_EQ(run_tool("predict", {"--moduli-at", states, "--out", dir.file("x.h5")}).exit_code, 2);
  EXPECT_EQ(run_tool("predict", {"--paper-table", "--params", params, "--moduli-at", states,
                                 "--out", dir.file("x.h5")})
                .exit_code,
            2);
  EXPECT_EQ(run_tool("predict", {"--paper-table", "--moduli-at", states, "--path", "dev:0.1",
                                 "--out", dir.file("x.h5")})
                .exit_code,
            2);
  EXPECT_EQ(run_tool("predict", {"--params", params, "--out", dir.file("x.h5")}).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir.file("x.h5")));
}

}  // namespace
}  // namespace anisogran::testing
