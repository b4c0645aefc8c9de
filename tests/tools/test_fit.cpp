// The fit tool: outputs of a full calibration, and clear errors (exit 1, no
// output) for inputs that are malformed or cannot determine the fits.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>

#include "core/series.hpp"
#include "support/registry_columns.hpp"
#include "tools/model_tool_inputs.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

TEST(FitTool, WritesParametersSeriesAndComparisonTable) {
  ScratchDir dir;
  const ModelToolInputs inputs(dir);
  auto args = inputs.fit_arguments(dir.file("params.yaml"));
  args.erase(std::find(args.begin(), args.end(), "--quiet"));
  for (const char* extra : {"--out-h5", "params.h5", "--table", "table"}) args.push_back(extra);
  args[args.size() - 3] = dir.file("params.h5");
  args.back() = dir.file("table");
  const ToolResult r = run_tool("fit", args);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const YAML::Node root = YAML::LoadFile(dir.file("params.yaml"));
  EXPECT_EQ(root["format"].as<std::string>(), "anisogran-model-parameters");
  EXPECT_NEAR(root["model"]["a_I"].as<double>(), 1.0, 0.02);
  EXPECT_NEAR(root["model"]["shear_modulus"]["g_I"].as<double>(), 130.0, 5.0);
  EXPECT_NEAR(root["model"]["bulk_modulus"]["nu_c"].as<double>(), 0.658, 0.005);
  bool found = false;
  for (const auto& fit : root["fits"]) {
    if (fit["name"].as<std::string>() != column::first_anisotropy_modulus) continue;
    const YAML::Node a = fit["parameters"]["a_I"];
    EXPECT_GT(a["standard_error"].as<double>(), 0.0);
    EXPECT_EQ(a["n_points"].as<int>(), 55);
    EXPECT_EQ(a["dof"].as<int>(), 54);
    EXPECT_EQ(a["flag"].as<std::string>(), "ok");
    EXPECT_TRUE(a["r_squared"] && a["reduced_chi2"]);
    found = true;
  }
  EXPECT_TRUE(found);

  const Series table = read_series_hdf5(dir.file("params.h5"));
  expect_registry_columns(table, "params.h5");
  EXPECT_EQ(table.attributes.at("parameters_format"), "anisogran-model-parameters");
  EXPECT_NE(
      table.attributes.at("rows").find(std::string(column::octahedral_shear_modulus) + "/g_I"),
      std::string::npos);
  EXPECT_GT(table.rows(), 20u);
  EXPECT_TRUE(fs::exists(dir.file("table.md")));
  EXPECT_TRUE(fs::exists(dir.file("table.csv")));
  EXPECT_NE(r.out.find("130 ± 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.0425"), std::string::npos);
  // Every calibration, `model` the first's (the paper's inputs held), the count printed.
  EXPECT_EQ(root["calibration"].as<std::string>(), "paper");
  for (const char* name : {"paper", "ours", "free"})
    EXPECT_TRUE(root["calibrations"][name]["model"]) << name;
  EXPECT_EQ(root["model"]["bulk_modulus"]["nu_c"].as<double>(), 0.658);
  EXPECT_NE(r.out.find("| paper (± standard error) | agrees | ours (± standard error) | agrees | "
                       "free (± standard error) | agrees |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Agree with the paper"), std::string::npos);
  EXPECT_NE(r.out.find("paper: compression branch ("), std::string::npos) << r.out;
  // The workflow's copy of the verdict rule gives fit's verdicts
  // (tests/workflow/check_verdicts.py).
  const std::string check = "/usr/bin/python3 " + source_path("tests/workflow/check_verdicts.py") +
                            " '" + dir.file("table.csv") + "'";
  EXPECT_EQ(WEXITSTATUS(std::system(check.c_str())), 0);
}

void expect_failure(const std::vector<std::string>& args, const std::string& out,
                    const std::vector<std::string>& fragments, int code = 1) {
  const ToolResult r = run_tool("fit", args);
  EXPECT_EQ(r.exit_code, code) << r.err;
  for (const auto& fragment : fragments)
    EXPECT_NE(r.err.find(fragment), std::string::npos) << "'" << fragment << "' not in " << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(FitTool, MissingColumnIsAnError) {
  ScratchDir dir;
  const ModelToolInputs inputs(dir, [](const std::string& kind, std::size_t i, Series& s) {
    if (kind == "moduli" && i == 2) s.names[6] = "bulk";
  });
  expect_failure(inputs.fit_arguments(dir.file("p.yaml")), dir.file("p.yaml"),
                 {"moduli_2.h5", "missing column '" + std::string(column::bulk_modulus) + "'"});
}

TEST(FitTool, MismatchedUnitIsAnError) {
  ScratchDir dir;
  const ModelToolInputs inputs(dir, [](const std::string& kind, std::size_t, Series& s) {
    if (kind == "compression") set_unit(s, column::scaled_pressure, "Pa");
  });
  expect_failure(inputs.fit_arguments(dir.file("p.yaml")), dir.file("p.yaml"),
                 {"compression.h5", "'" + std::string(column::scaled_pressure) + "'", "unit 'Pa'",
                  "expected '1'"});
}

TEST(FitTool, NonMonotonicShearStrainIsAnError) {
  ScratchDir dir;
  const ModelToolInputs inputs(dir, [](const std::string& kind, std::size_t i, Series& s) {
    if (kind == "shear" && i == 1) s.columns[0][50] = 0.0;
  });
  expect_failure(inputs.fit_arguments(dir.file("p.yaml")), dir.file("p.yaml"),
                 {"shear_1.h5", column::deviatoric_strain, "row 50"});
}

TEST(FitTool, ModuliAtOneVolumeFractionIsAnError) {
  ScratchDir dir;
  const ModelToolInputs inputs(dir);
  expect_failure({"--compression", inputs.compression, "--moduli", inputs.moduli[0], "--out",
                  dir.file("p.yaml")},
                 dir.file("p.yaml"), {"one volume fraction"});
}

TEST(FitTool, UsageErrors) {
  ScratchDir dir;
  // All exit 2, the tool's own checks included (docs/errors.md, C2, O5).
  expect_failure({"--out", dir.file("p.yaml")}, dir.file("p.yaml"), {"nothing to fit"}, 2);
  expect_failure({"--moduli", dir.file("absent.h5"), "--out", dir.file("p.yaml")},
                 dir.file("p.yaml"), {"absent.h5"}, 2);
  const ModelToolInputs inputs(dir);
  expect_failure({"--shear", inputs.shear[0], "--out", inputs.shear[0]}, "/nonexistent",
                 {"is the input"}, 2);
}

TEST(FitTool, CalibrationsAndTheirOptionsAreChecked) {
  ScratchDir dir;
  const ModelToolInputs inputs(dir);
  auto args = inputs.fit_arguments(dir.file("p.yaml"));
  for (const char* extra : {"--calibrations", "ours", "--rise-strain-limit", "0.2"})
    args.push_back(extra);
  const ToolResult ok = run_tool("fit", args);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const YAML::Node root = YAML::LoadFile(dir.file("p.yaml"));
  EXPECT_EQ(root["calibration"].as<std::string>(), "ours");
  EXPECT_FALSE(root["calibrations"]["paper"]);
  auto bad = inputs.fit_arguments(dir.file("q.yaml"));
  for (const char* extra : {"--calibrations", "paper,mine"}) bad.push_back(extra);
  expect_failure(bad, dir.file("q.yaml"), {"--calibrations", "mine"}, 2);
  auto negative = inputs.fit_arguments(dir.file("q.yaml"));
  for (const char* extra : {"--max-kinetic-ratio", "-1"}) negative.push_back(extra);
  expect_failure(negative, dir.file("q.yaml"), {"--max-kinetic-ratio"}, 2);
}

}  // namespace
}  // namespace anisogran::testing
