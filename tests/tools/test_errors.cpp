// The error catalogue of docs/errors.md as tests: each TEST names its rows (O1, C3, ...). Outputs
// are planned before any work (refused with exit 2 and one line, nothing read or computed), one
// exit-code contract (2: the command line, 1: the run), faults (full disk, kill during a write).
// Inputs are a gas of 50 spheres and the model tools' synthetic files: a few seconds in all.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "core/series.hpp"
#include "core/types.hpp"
#include "tools/model_tool_inputs.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

class Errors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = std::make_unique<ScratchDir>();
    ASSERT_NO_FATAL_FAILURE(make_gas(shared_->file("gas.h5"), 50));
    fs::copy_file(source_path("config/scenes/paper.yaml"), shared_->file("scene.yaml"));
  }
  static void TearDownTestSuite() { shared_.reset(); }
  void SetUp() override {
    // Each test works on its own copies, so that a test that wrongly writes over its input
    // cannot spoil another.
    fs::copy_file(shared_->file("gas.h5"), gas);
    fs::copy_file(shared_->file("scene.yaml"), scene);
    gas_bytes = file_bytes(gas);
    scene_bytes = file_bytes(scene);
  }
  std::string file(const std::string& name) const { return dir.file(name); }

  // The tool refuses with exit code `code`, one line "<tool>: error: ..." naming the tool once
  // and containing every fragment, writes nothing and leaves the inputs as they were.
  ToolResult expect_refused(const std::string& tool, const std::vector<std::string>& args, int code,
                            const std::vector<std::string>& fragments) {
    std::string label = tool;
    for (const auto& word : args) label += " " + word;
    const auto before = files_in_dir();
    const ToolResult r = run_tool(tool, args);
    EXPECT_EQ(r.exit_code, code) << label << "\n" << r.err;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << label << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(tool + ": error: ", 0), 0u) << label << "\n" << r.err;
    EXPECT_FALSE(contains(r.err, tool + ": error: " + tool + ":")) << label << "\n" << r.err;
    EXPECT_FALSE(contains(r.err, ": " + tool + ": ")) << label << "\n" << r.err;
    EXPECT_LT(r.err.size(), 400u) << label << "\n" << r.err;
    for (const auto& fragment : fragments)
      EXPECT_TRUE(contains(r.err, fragment)) << label << "\n'" << fragment << "' not in " << r.err;
    EXPECT_EQ(files_in_dir(), before) << label << ": a file was written or removed";
    EXPECT_TRUE(file_bytes(gas) == gas_bytes) << label << ": the input state changed";
    EXPECT_TRUE(file_bytes(scene) == scene_bytes) << label << ": the scene changed";
    return r;
  }

  std::vector<std::string> files_in_dir() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir.path()))
      names.push_back(entry.path().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  static std::unique_ptr<ScratchDir> shared_;
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5"), scene = dir.file("scene.yaml");
  std::string gas_bytes, scene_bytes;
};

std::unique_ptr<ScratchDir> Errors::shared_;

const std::vector<std::string> kPredictInitial{"--paper-table",
                                               "--initial-pressure",
                                               "0.1",
                                               "--initial-deviatoric-stress",
                                               "0",
                                               "--initial-deviatoric-fabric",
                                               "0",
                                               "--isotropic-fabric",
                                               "5",
                                               "--volume-fraction",
                                               "0.7",
                                               "--path",
                                               "dev:+0.01"};

std::vector<std::string> predict_args(std::vector<std::string> outputs) {
  std::vector<std::string> args = kPredictInitial;
  args.insert(args.end(), outputs.begin(), outputs.end());
  return args;
}

// ---------------------------------------------------------------- outputs (item 2)

TEST_F(Errors, O1_O2_ProbeCsvOverItsInputOrSceneIsRefused) {
  expect_refused(
      "probe",
      {"--in", gas, "--moduli", "--amplitude", "1e-6", "--csv", gas, "--out", file("m.h5")}, 2,
      {"--csv", "is the input", "--in"});
  expect_refused("probe",
                 {"--in", gas, "--scene", scene, "--moduli", "--amplitude", "1e-6", "--csv", scene,
                  "--out", file("m.h5")},
                 2, {"--csv", "is the input", "--scene"});
}

TEST_F(Errors, O3_TwoOutputsOfOneRunOnOnePathAreRefused) {
  const std::string x = file("x.h5");
  expect_refused("compress", {"--in", gas, "--nu", "0.5", "--out", x, "--series", x}, 2,
                 {"--series", "--out", "same file"});
  expect_refused("compress",
                 {"--in", gas, "--nu", "0.5", "--out", file("o.h5"), "--series", x, "--csv", x}, 2,
                 {"--csv", "--series", "same file"});
  expect_refused("compress",
                 {"--in", gas, "--nu", "0.5", "--out", file("o.h5"), "--snapshot", "0.4=" + x,
                  "--snapshot", "0.45=" + x},
                 2, {"--snapshot", "same file"});
  expect_refused("shear", {"--in", gas, "--to", "0.1", "--snapshot", "0.01=" + x, "--out", x}, 2,
                 {"--snapshot 0.01=", "--out", "same file"});
  expect_refused(
      "probe",
      {"--in", gas, "--mode", "isotropic", "--amplitudes", "1e-6", "--out", x, "--series", x}, 2,
      {"--series", "same file"});
  expect_refused("probe", {"--in", gas, "--moduli", "--amplitude", "1e-6", "--out", x, "--csv", x},
                 2, {"--csv", "same file"});
  expect_refused("measure", {"--in", gas, "--out", x, "--csv", x}, 2, {"--csv", "same file"});
  expect_refused("fit", {"--shear", gas, "--out", file("p.yaml"), "--out-h5", file("p.yaml")}, 2,
                 {"--out-h5", "same file"});
  expect_refused("predict", predict_args({"--csv", x, "--out", x}), 2, {"--out", "same file"});
}

TEST_F(Errors, O4_TheSameFileUnderAnotherSpellingIsStillTheSameFile) {
  fs::create_directory(file("sub"));
  const std::string other = (dir.path() / "sub" / ".." / "gas.h5").string();
  expect_refused("relax", {"--in", gas, "--out", other}, 2, {"is the input"});
  fs::create_hard_link(gas, file("link.h5"));
  expect_refused("measure", {"--in", gas, "--out", file("link.h5")}, 2, {"is the input"});
  fs::remove(file("link.h5"));
  fs::remove(file("sub"));
}

TEST_F(Errors, O5_EveryToolRefusesToWriteOverItsInput) {
  expect_refused("generate", {"--n", "50", "--scene", scene, "--out", scene}, 2, {"is the input"});
  expect_refused("compress", {"--in", gas, "--nu", "0.5", "--out", gas}, 2, {"is the input"});
  expect_refused("relax", {"--in", gas, "--out", gas}, 2, {"is the input"});
  expect_refused("shear", {"--in", gas, "--to", "0.1", "--out", gas}, 2, {"is the input"});
  // Refused before the reference relaxation: nothing but the error is printed.
  const ToolResult r = expect_refused(
      "probe", {"--in", gas, "--moduli", "--amplitude", "1e-6", "--out", gas}, 2, {"is the input"});
  EXPECT_FALSE(contains(r.err, "reference relaxed")) << r.err;
  expect_refused("measure", {"--in", gas, "--out", gas}, 2, {"is the input"});
  expect_refused("fit", {"--shear", gas, "--out", gas}, 2, {"is the input", "--shear"});
  expect_refused("predict", {"--paper-table", "--moduli-at", gas, "--out", gas}, 2,
                 {"is the input", "--moduli-at"});
}

TEST_F(Errors, O6_AnOutputInAMissingFolderIsRefusedBeforeTheRun) {
  const std::string missing = file("nodir") + "/x";
  // The computation would take minutes; the refusal must come first (and fast).
  expect_refused("compress",
                 {"--in", gas, "--nu", "0.64", "--rate", "1", "--out", file("o.h5"), "--csv",
                  missing + ".csv"},
                 2, {"--csv", "folder", "does not exist"});
  expect_refused("compress",
                 {"--in", gas, "--nu", "0.64", "--rate", "1", "--out", file("o.h5"), "--series",
                  missing + ".h5"},
                 2, {"--series", "does not exist"});
  expect_refused(
      "shear",
      {"--in", gas, "--to", "0.1", "--out", file("o.h5"), "--snapshot", "0.05=" + missing + ".h5"},
      2, {"--snapshot", "does not exist"});
  expect_refused("fit", {"--shear", gas, "--out", file("p.yaml"), "--table", missing}, 2,
                 {"--table", "does not exist"});
  expect_refused("generate", {"--n", "50", "--out", missing + ".h5"}, 2, {"does not exist"});
  expect_refused("predict", predict_args({"--out", file("p.h5"), "--csv", missing + ".csv"}), 2,
                 {"--csv", "does not exist"});
}

TEST_F(Errors, O7_AnOutputThatIsAFolderIsRefused) {
  fs::create_directory(file("folder"));
  expect_refused("measure", {"--in", gas, "--csv", file("folder")}, 2, {"--csv", "is a folder"});
  expect_refused("relax", {"--in", gas, "--out", file("folder")}, 2, {"--out", "is a folder"});
  fs::remove(file("folder"));
}

// The HDF5 writers on a full file system: exit 1, one line, no temporary, no crash. Needs a
// tiny tmpfs (root); skipped where it cannot be mounted.
TEST_F(Errors, F1_AFullDiskIsARunTimeErrorWithOneLine) {
  const std::string tiny = file("tiny");
  fs::create_directory(tiny);
  if (std::system(("mount -t tmpfs -o size=64k tmpfs " + tiny + " 2>/dev/null").c_str()) != 0) {
    fs::remove(tiny);
    GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  }
  const ToolResult state = run_tool("generate", {"--n", "3000", "--out", tiny + "/gas.h5"});
  const ToolResult series = run_tool("measure", {"--in", gas, "--out", tiny + "/m.h5"});
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(tiny)) left.push_back(entry.path().string());
  std::system(("umount " + tiny).c_str());
  fs::remove_all(tiny);
  EXPECT_EQ(state.exit_code, 1) << state.err;
  EXPECT_EQ(lines_of(state.err).size(), 1u) << state.err;
  EXPECT_TRUE(contains(state.err, "No space left on device")) << state.err;
  EXPECT_TRUE(contains(state.err, "gas.h5")) << state.err;
  EXPECT_EQ(series.exit_code, 0) << series.err;  // a small file still fits
  EXPECT_EQ(left, std::vector<std::string>{tiny + "/m.h5"}) << "a temporary was left behind";
}

// ---------------------------------------------------------------- the exit-code contract (item 3)

TEST_F(Errors, C1_NonFiniteValuesAreRefused) {
  expect_refused("shear", {"--in", gas, "--to", "nan", "--out", file("o.h5")}, 2,
                 {"--to", "finite", "nan"});
  expect_refused("shear", {"--in", gas, "--turning-points", "0.1,inf", "--out", file("o.h5")}, 2,
                 {"--turning-points", "finite"});
  expect_refused("compress", {"--in", gas, "--nu", "nan", "--out", file("o.h5")}, 2, {"--nu"});
  expect_refused("predict",
                 {"--paper-table", "--initial-pressure", "nan", "--initial-deviatoric-stress", "0",
                  "--initial-deviatoric-fabric", "0", "--isotropic-fabric", "5",
                  "--volume-fraction", "0.7", "--path", "dev:+0.01", "--out", file("p.h5")},
                 2, {"--initial-pressure", "finite"});
}

TEST_F(Errors, C2_ValuesTheToolChecksAreUsageErrors) {
  expect_refused("generate", {"--n", "50", "--w", "11", "--out", file("g.h5")}, 2, {"--w", "11"});
  expect_refused("generate", {"--n", "1", "--out", file("g.h5")}, 2, {"--n", "2 <= N"});
  expect_refused("compress", {"--in", gas, "--nu", "1.5", "--out", file("o.h5")}, 2,
                 {"--nu", "1.5", "(0, 1)"});
  expect_refused("compress",
                 {"--in", gas, "--nu", "0.5", "--snapshot", "0.4", "--out", file("o.h5")}, 2,
                 {"--snapshot", "expected VALUE=FILE"});
  expect_refused(
      "compress",
      {"--in", gas, "--nu", "0.5", "--snapshot", "x=" + file("s.h5"), "--out", file("o.h5")}, 2,
      {"--snapshot", "'x' is not a finite number"});
  expect_refused("shear", {"--in", gas, "--out", file("o.h5")}, 2, {"--to", "--turning-points"});
  expect_refused("fit", {"--out", file("p.yaml")}, 2, {"nothing to fit"});
  std::vector<std::string> bad_path = predict_args({"--out", file("p.h5")});
  *std::find(bad_path.begin(), bad_path.end(), "dev:+0.01") = "shear:1";
  expect_refused("predict", bad_path, 2, {"--path", "shear:1"});
}

TEST_F(Errors, C3_AMissingInputFileIsAUsageError) {
  const std::string missing = file("missing.h5");
  for (const std::string tool : {"measure", "relax"})
    expect_refused(tool, {"--in", missing, "--out", file("o.h5")}, 2, {"--in", missing, "no such"});
  expect_refused("compress", {"--in", missing, "--nu", "0.5", "--out", file("o.h5")}, 2,
                 {"--in", "no such file"});
  expect_refused("shear", {"--in", missing, "--to", "0.1", "--out", file("o.h5")}, 2,
                 {"--in", "no such file"});
  expect_refused("probe",
                 {"--in", missing, "--moduli", "--amplitude", "1e-6", "--out", file("o.h5")}, 2,
                 {"--in", "no such file"});
  expect_refused("relax", {"--in", gas, "--scene", file("none.yaml"), "--out", file("o.h5")}, 2,
                 {"--scene", "no such file"});
  expect_refused("generate", {"--n", "50", "--scene", file("none.yaml"), "--out", file("g.h5")}, 2,
                 {"--scene", "no such file"});
  expect_refused("fit", {"--shear", missing, "--out", file("p.yaml")}, 2, {"--shear"});
  expect_refused("predict", {"--paper-table", "--moduli-at", missing, "--out", file("p.h5")}, 2,
                 {"--moduli-at"});
}

TEST_F(Errors, C4_RangeMessagesAreReadable) {
  const ToolResult r =
      expect_refused("compress", {"--in", gas, "--nu", "0.5", "--rate", "0", "--out", file("o.h5")},
                     2, {"--rate", "expected a number > 0, got '0'"});
  EXPECT_FALSE(contains(r.err, "179769")) << r.err;
  expect_refused("relax", {"--in", gas, "--kinetic-tolerance", "-1", "--out", file("o.h5")}, 2,
                 {"--kinetic-tolerance", "> 0"});
  expect_refused("predict", predict_args({"--tolerance", "-1", "--out", file("p.h5")}), 2,
                 {"--tolerance", "expected a number >= 0, got '-1'"});
  expect_refused("fit", {"--shear", gas, "--g3", "0", "--out", file("p.yaml")}, 2, {"--g3", "> 0"});
}

TEST_F(Errors, C5_NegativeValuesOfCountsAreRefused) {
  expect_refused("generate", {"--n", "-5", "--out", file("g.h5")}, 2,
                 {"--n", "expected a whole number >= 0, got '-5'"});
  expect_refused("generate", {"--n", "50", "--seed", "-1", "--out", file("g.h5")}, 2,
                 {"--seed", "-1"});
  expect_refused("compress",
                 {"--in", gas, "--nu", "0.5", "--series-interval", "-1", "--out", file("o.h5")}, 2,
                 {"--series-interval", "-1"});
  expect_refused("shear",
                 {"--in", gas, "--to", "0.1", "--series-interval", "-1", "--out", file("o.h5")}, 2,
                 {"--series-interval", "-1"});
  expect_refused("relax", {"--in", gas, "--max-relax-steps", "-3", "--out", file("o.h5")}, 2,
                 {"--max-relax-steps"});
}

TEST_F(Errors, C6_RunTimeFailuresExitOneAndNameTheToolOnce) {
  // A file that is not a packing state: a run-time failure (exit 1).
  expect_refused("measure", {"--in", scene}, 1, {scene, "HDF5"});
  // A snapshot the path never reaches: known only from the input's strain (exit 1).
  const ToolResult r = run_tool("shear", {"--in", gas, "--to", "0.1", "--snapshot",
                                          "0.2=" + file("s.h5"), "--out", file("o.h5")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("shear: error: ", 0), 0u) << r.err;
  EXPECT_FALSE(contains(r.err, "shear: error: shear:")) << r.err;
  EXPECT_FALSE(contains(r.err, ": shear: ")) << r.err;  // "gas.h5: shear: ..." named it twice
  EXPECT_TRUE(contains(r.err, "gas.h5: --snapshot at eps_dev = 0.2")) << r.err;
  EXPECT_FALSE(fs::exists(file("o.h5")));
}

TEST_F(Errors, C7_QuietMeansQuiet) {
  const ToolResult r =
      run_ok("relax", {"--in", gas, "--out", file("r.h5"), "--max-relax-steps", "10", "--quiet"});
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(Errors, C8_NumbersInAttributesAreExact) {
  const ModelToolInputs inputs(dir);
  const std::string params = file("params.yaml"), out = file("p.h5");
  run_ok("fit", inputs.fit_arguments(params));
  std::vector<std::string> args = predict_args({"--sdev-max", "0.123456789", "--fdev-max", "1e-7",
                                                "--beta-f", "2.5", "--out", out, "--quiet"});
  args[0] = "--params";
  args.insert(args.begin() + 1, params);
  run_ok("predict", args);
  const Series series = read_series_hdf5(out);
  EXPECT_EQ(series.attributes.at("s_dev_max"), "0.123456789");
  EXPECT_EQ(series.attributes.at("F_dev_max"), "1e-07");
  EXPECT_EQ(series.attributes.at("beta_F"), "2.5");
  EXPECT_EQ(exact_number(1e-8), "1e-08");
  EXPECT_EQ(std::stod(exact_number(0.1 + 0.2)), 0.1 + 0.2);
}

}  // namespace
}  // namespace anisogran::testing
