// The error catalogue of docs/errors.md as tests: each TEST names its rows (O1, C3, ...). Outputs
// are planned before any work (refused with exit 2 and one line, nothing read or computed), one
// exit-code contract (2: the command line, 1: the run), faults (full disk, kill during a write).
// Inputs are a gas of 50 spheres and the model tools' synthetic files: a few seconds in all.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

// A 64 KiB tmpfs mounted on a new folder (root only): false, and no folder, where it cannot be.
bool mount_tiny_file_system(const std::string& folder) {
  fs::create_directory(folder);
  if (std::system(("mount -t tmpfs -o size=64k tmpfs " + folder + " 2>/dev/null").c_str()) == 0)
    return true;
  fs::remove(folder);
  return false;
}

// predict's initial state and path with a parameters file (any existing file: the command line
// is checked before it is read) and the given outputs.
std::vector<std::string> predict_args(const std::string& params, std::vector<std::string> outputs) {
  std::vector<std::string> args{"--params",
                                params,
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
  expect_refused("predict", predict_args(scene, {"--csv", x, "--out", x}), 2,
                 {"--out", "same file"});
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
  expect_refused("predict", predict_args(scene, {"--out", file("p.h5"), "--csv", missing + ".csv"}),
                 2, {"--csv", "does not exist"});
}

TEST_F(Errors, O7_AnOutputThatIsAFolderIsRefused) {
  fs::create_directory(file("folder"));
  expect_refused("measure", {"--in", gas, "--csv", file("folder")}, 2, {"--csv", "is a folder"});
  expect_refused("relax", {"--in", gas, "--out", file("folder")}, 2, {"--out", "is a folder"});
  fs::remove(file("folder"));
}

// The checkpoint "<out>.checkpoint.h5" is an output: the run writes it and its clean-up removes
// it, so an input or another output on that path was lost (docs/errors.md O10).
TEST_F(Errors, O10_TheCheckpointPathIsAnOutput) {
  const std::string k27 = file("k27.h5");
  fs::copy_file(gas, k27 + ".checkpoint.h5");
  expect_refused("relax", {"--in", k27 + ".checkpoint.h5", "--out", k27}, 2,
                 {"--out (its checkpoint) '" + k27 + ".checkpoint.h5': is the input --in"});
  EXPECT_TRUE(file_bytes(k27 + ".checkpoint.h5") == gas_bytes);
  fs::remove(k27 + ".checkpoint.h5");
  const std::string k21 = file("k21.h5");
  expect_refused("compress",
                 {"--in", gas, "--nu", "0.5", "--series", k21 + ".checkpoint.h5", "--out", k21}, 2,
                 {"--out (its checkpoint)", "--series '" + k21 + ".checkpoint.h5'", "same file"});
  const std::string x = file("X.h5");
  expect_refused("shear",
                 {"--in", gas, "--to", "0.1", "--series", x + ".checkpoint.h5", "--out", x}, 2,
                 {"--out (its checkpoint)", "--series", "same file"});
  const std::string k22 = file("k22.h5");
  expect_refused(
      "shear",
      {"--in", gas, "--to", "0.1", "--snapshot", "0.01=" + k22 + ".checkpoint.h5", "--out", k22}, 2,
      {"--out (its checkpoint)", "--snapshot 0.01=", "same file"});
}

// The clean-up of a successful run removes the temporaries "<output>.tmp-<pid>-<hex>" of killed
// writers; an input of that name is kept (O11).
TEST_F(Errors, O11_TheCleanUpNeverRemovesAnInput) {
  const std::string out = file("o.h5");
  const std::string input = out + ".tmp-999999999-ab";  // no such process
  fs::copy_file(gas, input);
  run_ok("relax", {"--in", input, "--out", out, "--max-relax-steps", "10", "--quiet"});
  EXPECT_TRUE(file_bytes(input) == gas_bytes) << "the input was removed or changed";
}

// An output that exists and is not a regular file is never replaced (O12): a state, series or
// checkpoint (HDF5) is refused; a CSV is written through a FIFO or a device.
TEST_F(Errors, O12_DevicesAndPipesAreNeverReplaced) {
  expect_refused("generate", {"--n", "50", "--out", "/dev/full"}, 2,
                 {"--out '/dev/full': is a character device, not a regular file"});
  expect_refused("measure", {"--in", gas, "--out", "/dev/null"}, 2,
                 {"--out '/dev/null': is a character device"});
  const std::string fifo = file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused("compress", {"--in", gas, "--nu", "0.5", "--series", fifo, "--out", file("o.h5")},
                 2, {"--series", "is a FIFO (named pipe)"});
  // The CSV goes through the FIFO to its reader.
  const std::string received = file("received.csv");
  ASSERT_EQ(std::system(("cat '" + fifo + "' > '" + received + "' &").c_str()), 0);
  run_ok("measure", {"--in", gas, "--csv", fifo, "--quiet"});
  for (int wait = 0; wait < 100 && file_bytes(received).empty(); ++wait) ::usleep(20000);
  EXPECT_EQ(file_bytes(received).rfind("time [s],", 0), 0u) << file_bytes(received);
  EXPECT_TRUE(fs::is_fifo(fifo));
  run_ok("measure", {"--in", gas, "--csv", "/dev/null", "--quiet"});
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // /dev/stdout names the tests' capture file: the CSV replaces it, the link stays.
  const ToolResult r = run_ok("measure", {"--in", gas, "--csv", "/dev/stdout", "--quiet"});
  EXPECT_EQ(r.out.rfind("time [s],", 0), 0u) << r.out;
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
  // A device made with mknod (as root) is refused like /dev/full.
  const std::string node = file("node");
  if (::mknod(node.c_str(), S_IFCHR | 0600, makedev(1, 3)) == 0) {
    expect_refused("generate", {"--n", "50", "--out", node}, 2, {"is a character device"});
    EXPECT_TRUE(fs::is_character_file(node));
  }
  // A link to a regular file is written at the file it names and stays a link.
  const std::string target = file("target.h5"), link = file("link.h5");
  fs::create_symlink(target, link);
  run_ok("relax", {"--in", gas, "--out", link, "--max-relax-steps", "10", "--quiet"});
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_regular_file(target));
}

// Text writers give the system's reason: a CSV through /dev/full (F4).
TEST_F(Errors, F4_TextWritersGiveTheSystemsReason) {
  const ToolResult r = run_tool("measure", {"--in", gas, "--csv", "/dev/full", "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_TRUE(contains(r.err, "/dev/full: cannot write the CSV file: No space left on device"))
      << r.err;
}

// The HDF5 writers on a full file system: exit 1, one line, no temporary, no crash. Needs a
// tiny tmpfs (root); skipped where it cannot be mounted.
TEST_F(Errors, F1_AFullDiskIsARunTimeErrorWithOneLine) {
  const std::string tiny = file("tiny");
  if (!mount_tiny_file_system(tiny)) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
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

// All or nothing (F5): an output that fails late (on a full disk, after the run and its other
// outputs were computed) leaves none of the run's outputs, only its inputs. A full tmpfs holds
// the failing output; the others would go beside the inputs. Skipped where no tmpfs can be mounted.
TEST_F(Errors, F5_ALateFailureLeavesNoneOfTheRunsOutputs) {
  const std::string full = file("full");
  if (!mount_tiny_file_system(full)) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  std::system(("dd if=/dev/zero of=" + full + "/fill bs=1k count=64 2>/dev/null").c_str());
  const ModelToolInputs inputs(dir);
  const std::string params = file("params.yaml");
  run_ok("fit", inputs.fit_arguments(params));
  const std::string e = file("e.h5"), on_full = full + "/late";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"compress",
       {"--in", gas, "--nu", "0.32", "--rate", "1000", "--out", e, "--series", on_full + ".h5"}},
      {"compress",
       {"--in", gas, "--nu", "0.32", "--rate", "1000", "--out", e, "--series", file("s.h5"),
        "--csv", on_full + ".csv"}},
      {"shear", {"--in", gas, "--to", "0.001", "--out", e, "--series", on_full + ".h5"}},
      {"measure", {"--in", gas, "--out", e, "--csv", on_full + ".csv"}},
      {"probe",
       {"--in", gas, "--mode", "isotropic", "--amplitudes", "1e-6", "--out", e, "--series",
        on_full + ".h5"}},
      {"probe",
       {"--in", gas, "--mode", "isotropic", "--amplitudes", "1e-6", "--out", e, "--series",
        file("s.h5"), "--csv", on_full + ".csv"}},
      {"fit",
       [&] {
         std::vector<std::string> args = inputs.fit_arguments(file("p.yaml"));
         args.insert(args.end(), {"--out-h5", file("p.h5"), "--table", on_full});
         return args;
       }()},
      {"predict",
       [&] {
         return predict_args(params, {"--out", e, "--csv", on_full + ".csv"});
       }()},
  };
  for (const auto& [tool, args] : cases) {
    std::string label = tool;
    for (const auto& word : args) label += " " + word;
    const auto before = files_in_dir();
    const ToolResult r = run_tool(tool, args);
    EXPECT_EQ(r.exit_code, 1) << label << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, tool + ": error: ")) << label << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "No space left on device")) << label << "\n" << r.err;
    EXPECT_EQ(files_in_dir(), before) << label << ": an output (or a temporary) was left";
    EXPECT_TRUE(file_bytes(gas) == gas_bytes) << label << ": the input state changed";
  }
  std::system(("umount " + full).c_str());
  fs::remove_all(full);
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
  expect_refused("shear",
                 {"--in", gas, "--to", "0.1", "--pair-layout", "grid", "--out", file("o.h5")}, 2,
                 {"--pair-layout", "grid", "list", "cluster"});
  expect_refused("fit", {"--out", file("p.yaml")}, 2, {"nothing to fit"});
  std::vector<std::string> bad_path = predict_args(scene, {"--out", file("p.h5")});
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
  expect_refused("predict", predict_args(scene, {"--tolerance", "-1", "--out", file("p.h5")}), 2,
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

// A rate whose path would need more than 1e10 time steps (kMaximumPathSteps): the step count
// overflowed and the run "reached" its target in no steps (C11).
TEST_F(Errors, C11_ARateThatCannotReachTheTargetIsRefused) {
  for (const std::string rate : {"1e-13", "1e-300"})
    expect_refused("compress", {"--in", gas, "--nu", "0.71", "--rate", rate, "--out", file("o.h5")},
                   2, {"--rate " + rate + ": reaching nu = 0.71", "time steps", "larger --rate"});
  expect_refused("shear", {"--in", gas, "--rate", "1e-300", "--to", "0.02", "--out", file("o.h5")},
                 2, {"--rate 1e-300: reaching the end of the path", "time steps"});
}

// An empty file name is not an option left out (C12).
TEST_F(Errors, C12_AnEmptyFileNameIsAUsageError) {
  expect_refused("generate", {"--n", "50", "--out", ""}, 2, {"--out", "expected a file name"});
  expect_refused("relax", {"--in", "", "--out", file("o.h5")}, 2, {"--in", "expected a file name"});
}

// A state whose datasets declare more values than its file can hold (N = 1e12 or 1e9 in a
// 47 kB file): exit 1 naming the file and the dataset, before any allocation (I9).
TEST_F(Errors, I9_SizesAFileClaimsAreChecked) {
  // Replaces `dataset` by a chunked one of `rows` rows (x columns) with no storage allocated.
  const auto forge = [](const std::string& path, const char* dataset, hsize_t rows,
                        hsize_t columns) {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5Ldelete(f, dataset, H5P_DEFAULT);
    const hsize_t dims[2] = {rows, columns}, chunk[2] = {1024, columns};
    const int rank = columns > 1 ? 2 : 1;
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t creation = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(creation, rank, chunk);
    const hid_t d =
        H5Dcreate2(f, dataset, H5T_IEEE_F64LE, space, H5P_DEFAULT, creation, H5P_DEFAULT);
    ASSERT_GE(d, 0);
    H5Dclose(d);
    H5Pclose(creation);
    H5Sclose(space);
    H5Fclose(f);
  };
  const std::string huge = file("huge.h5"), big = file("big.h5");
  fs::copy_file(gas, huge);
  ASSERT_NO_FATAL_FAILURE(forge(huge, "/particles/radius", 1000000000000ull, 1));
  fs::copy_file(gas, big);
  ASSERT_NO_FATAL_FAILURE(forge(big, "/particles/position", 1000000000ull, 3));
  const std::string huge_bytes = file_bytes(huge), big_bytes = file_bytes(big);
  for (const std::string tool : {"measure", "relax", "convert"}) {
    const std::string out = file(tool == "convert" ? "o.data" : "o.h5");
    expect_refused(tool, {"--in", huge, "--out", out}, 1,
                   {huge + ": dataset /particles/radius: declares shape [1000000000000]",
                    "more than the file's"});
    expect_refused(tool, {"--in", big, "--out", out}, 1,
                   {big + ": dataset /particles/position: declares shape [1000000000,3]"});
  }
  expect_refused("compress", {"--in", huge, "--nu", "0.5", "--out", file("o.h5")}, 1,
                 {"/particles/radius", "declares"});
  expect_refused("shear", {"--in", huge, "--to", "0.1", "--out", file("o.h5")}, 1,
                 {"/particles/radius", "declares"});
  expect_refused("probe", {"--in", big, "--moduli", "--amplitude", "1e-6", "--out", file("o.h5")},
                 1, {"/particles/position", "declares"});
  EXPECT_TRUE(file_bytes(huge) == huge_bytes && file_bytes(big) == big_bytes);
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

// Whole numbers past what their type holds are refused as typed, not clamped (C13).
TEST_F(Errors, C13_WholeNumbersOutOfRangeAreRefusedAsTyped) {
  expect_refused("generate", {"--seed", "18446744073709551616", "--n", "50", "--out", file("g.h5")},
                 2, {"--seed", "'18446744073709551616'", "18446744073709551615"});
  expect_refused("generate", {"--n", "99999999999999999999999", "--out", file("g.h5")}, 2,
                 {"--n", "'99999999999999999999999'"});
  expect_refused("generate", {"--n", "1000000000", "--out", file("g.h5")}, 2,
                 {"--n = 1000000000 is out of range"});
  expect_refused("compress",
                 {"--in", gas, "--nu", "0.5", "--series-interval", "99999999999999999999", "--out",
                  file("o.h5")},
                 2, {"--series-interval", "'99999999999999999999'"});
}

// Values wrong on the command line whatever the input are exit 2, even where the tool finds
// them late (C14).
TEST_F(Errors, C14_CommandLineValuesTheToolChecksAreUsageErrors) {
  const auto predict_with = [&](const std::string& option, const std::string& value) {
    std::vector<std::string> args = predict_args(scene, {"--out", file("p.h5")});
    const auto at = std::find(args.begin(), args.end(), option);
    *(at + 1) = value;
    return args;
  };
  expect_refused("predict", predict_with("--initial-pressure", "-0.01"), 2,
                 {"--initial-pressure", ">= 0", "'-0.01'"});
  expect_refused("predict", predict_with("--volume-fraction", "1.5"), 2,
                 {"--volume-fraction", "between 0 and 1", "'1.5'"});
  expect_refused("predict", predict_with("--isotropic-fabric", "-1"), 2,
                 {"--isotropic-fabric", ">= 0", "'-1'"});
  std::vector<std::string> paper_path = predict_args(scene, {"--out", file("p.h5")});
  paper_path.erase(paper_path.begin(), paper_path.begin() + 2);
  paper_path.insert(paper_path.begin(), "--paper-table");
  expect_refused("predict", paper_path, 2, {"--paper-table", "--moduli-at"});
  expect_refused("shear", {"--in", gas, "--turning-points", "0.02,0.02", "--out", file("o.h5")}, 2,
                 {"--turning-points", "turning point 2", "repeats"});
  expect_refused("generate", {"--n", "50", "--out", file(std::string(5000, 'a') + ".h5")}, 2,
                 {"--out", "5003 characters", "choose a shorter name"});
  // Two snapshots at one value: refused before --in is read (a broken input would otherwise
  // make it a run-time error, exit 1), by compress and shear alike.
  const std::string broken = file("broken.h5");
  std::ofstream(broken) << "not HDF5";
  expect_refused("shear",
                 {"--in", broken, "--to", "0.1", "--snapshot", "0.01=" + file("a.h5"), "--snapshot",
                  "0.010=" + file("b.h5"), "--out", file("o.h5")},
                 2, {"--snapshot", "a second snapshot at the same value"});
  expect_refused("compress",
                 {"--in", broken, "--nu", "0.5", "--snapshot", "0.4=" + file("a.h5"), "--snapshot",
                  "0.40=" + file("b.h5"), "--out", file("o.h5")},
                 2, {"--snapshot", "a second snapshot at the same value"});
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
  const std::vector<std::string> args =
      predict_args(params, {"--sdev-max", "0.123456789", "--fdev-max", "1e-7", "--beta-f", "2.5",
                            "--out", out, "--quiet"});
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
