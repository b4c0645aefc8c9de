// Checkpoint and resume of shear, relax and compress (engine/checkpoint.hpp,
// protocols/checkpoint_file.hpp): a run interrupted by SIGTERM (final checkpoint, exit 3) or
// killed by SIGKILL after a periodic checkpoint, then resumed with --resume, writes the same
// outputs, bit for bit, as the uninterrupted run; a checkpoint of another run is refused; the
// checkpoint is gone after success.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/series.hpp"
#include "core/state_io.hpp"
#include "tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

// A tool started in the background (stdout and stderr to /dev/null).
class Running {
 public:
  Running(const std::string& tool, const std::vector<std::string>& args) {
    const std::string program = std::string(ANISOGRAN_BIN_DIR) + "/" + tool;
    pid_ = ::fork();
    if (pid_ == 0) {
      std::vector<char*> argv{const_cast<char*>(program.c_str())};
      for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
      argv.push_back(nullptr);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execv(program.c_str(), argv.data());
      ::_exit(127);
    }
  }
  // Waits (up to 60 s) until `path` exists or the run has ended; true if it exists.
  bool wait_for(const std::string& path) {
    for (int k = 0; k < 6000; ++k) {
      if (fs::exists(path)) return true;
      if (finished()) return fs::exists(path);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  // Sends the signal and returns the exit code (128 + signal when it died of one).
  int stop(int signal_number) {
    if (!done_) ::kill(pid_, signal_number);
    return wait();
  }
  int wait() {
    if (!done_) {
      ::waitpid(pid_, &status_, 0);
      done_ = true;
    }
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
  }

 private:
  bool finished() {
    if (done_) return true;
    if (::waitpid(pid_, &status_, WNOHANG) == pid_) done_ = true;
    return done_;
  }
  pid_t pid_ = -1;
  int status_ = 0;
  bool done_ = false;
};

void expect_same_state(const std::string& expected, const std::string& actual) {
  const PackingState a = read_state(expected), b = read_state(actual);
  EXPECT_EQ(a.step, b.step) << actual;
  EXPECT_EQ(a.time, b.time) << actual;
  EXPECT_TRUE(a.box.lengths == b.box.lengths) << actual;
  EXPECT_TRUE(a.box.strain == b.box.strain) << actual;
  ASSERT_EQ(a.particles.position.size(), b.particles.position.size());
  for (std::size_t i = 0; i < a.particles.position.size(); ++i) {
    ASSERT_TRUE(a.particles.position[i] == b.particles.position[i]) << actual << " particle " << i;
    ASSERT_TRUE(a.particles.velocity[i] == b.particles.velocity[i]) << actual << " particle " << i;
  }
}

void expect_same_series(const std::string& expected, const std::string& actual) {
  const Series a = read_series_hdf5(expected), b = read_series_hdf5(actual);
  EXPECT_EQ(a.names, b.names);
  EXPECT_EQ(a.attributes, b.attributes);
  EXPECT_EQ(a.columns, b.columns) << actual;
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// Each test starts from one jammed packing of 400 spheres, made once per ctest run (only read),
// and writes into a scratch folder of its own.
class Checkpoint : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { state_ = shared_compressed("checkpoint", 400); }
  inline static std::string state_;
  ScratchDir scratch;
  const std::string& state = state_;
};

// Interrupted twice (SIGTERM at the first checkpoint, SIGKILL at a later one), resumed each
// time: the final state, the series and the snapshot equal the uninterrupted run's.
TEST_F(Checkpoint, ShearResumedAfterSigtermAndSigkillIsBitIdentical) {
  const auto args = [&](const std::string& name, const std::string& threads = "1") {
    return std::vector<std::string>{"--in",       state,
                                    "--rate",     "300",
                                    "--to",       "0.15",
                                    "--snapshot", "0.05=" + scratch.file(name + "_snap.h5"),
                                    "--series",   scratch.file(name + "_series.h5"),
                                    "--out",      scratch.file(name + ".h5"),
                                    "--quiet",    "--threads",
                                    threads};
  };
  run_ok("shear", args("reference"));
  const std::string out = scratch.file("run.h5"), checkpoint = out + ".checkpoint.h5";
  const auto checkpointed = with(args("run"), {"--checkpoint-interval", "0.05"});
  {
    Running run("shear", checkpointed);
    ASSERT_TRUE(run.wait_for(checkpoint)) << "no checkpoint was written";
    EXPECT_EQ(run.stop(SIGTERM), 3) << "an interrupted run exits 3";
    EXPECT_TRUE(fs::exists(checkpoint));
    EXPECT_FALSE(fs::exists(out));
  }
  {
    fs::remove(checkpoint);  // wait for a fresh periodic one, then kill without warning
    Running run("shear", with(checkpointed, {"--resume"}));
    ASSERT_TRUE(run.wait_for(checkpoint));
    EXPECT_EQ(run.stop(SIGKILL), 128 + SIGKILL);
  }
  // A temporary that a killed writer left behind (its process is gone) is removed on success;
  // one whose writer still runs (this test) is not.
  const std::string stale = out + ".tmp-999999999-dead",
                    alive = out + ".tmp-" + std::to_string(::getpid()) + "-beef";
  for (const std::string& path : {stale, alive}) std::ofstream(path) << "partial";
  // Also on another thread count: results do not depend on it.
  run_ok("shear", with(args("run", "2"), {"--resume"}));
  EXPECT_FALSE(fs::exists(checkpoint)) << "the checkpoint is removed after success";
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(alive));
  expect_same_state(scratch.file("reference.h5"), out);
  expect_same_series(scratch.file("reference_series.h5"), scratch.file("run_series.h5"));
  expect_same_state(scratch.file("reference_snap.h5"), scratch.file("run_snap.h5"));
}

// Snakemake removes a failed job's outputs (a folder of snapshots among them) before it reruns
// the job; a resumed run would not write those snapshots again, so it starts over.
TEST_F(Checkpoint, ShearStartsOverWhenASnapshotWrittenBeforeTheCheckpointIsGone) {
  const auto args = [&](const std::string& name) {
    return std::vector<std::string>{"--in",       state,
                                    "--rate",     "300",
                                    "--to",       "0.12",
                                    "--snapshot", "0.02=" + scratch.file(name + "_snap.h5"),
                                    "--out",      scratch.file(name + ".h5"),
                                    "--quiet"};
  };
  run_ok("shear", args("reference"));
  const std::string out = scratch.file("run.h5"), checkpoint = out + ".checkpoint.h5";
  const std::string snapshot = scratch.file("run_snap.h5");
  {
    Running run("shear", with(args("run"), {"--checkpoint-interval", "0.05"}));
    ASSERT_TRUE(run.wait_for(snapshot));
    fs::remove(checkpoint);
    ASSERT_TRUE(run.wait_for(checkpoint)) << "no checkpoint after the snapshot";
    EXPECT_EQ(run.stop(SIGTERM), 3);
  }
  fs::remove(snapshot);
  const ToolResult resumed = run_tool("shear", with(args("run"), {"--resume"}));
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(contains(resumed.err, "not resumed")) << resumed.err;
  expect_same_state(scratch.file("reference.h5"), out);
  expect_same_state(scratch.file("reference_snap.h5"), snapshot);
}

// SIGTERM at the first checkpoint, SIGKILL at a later one, for damped dynamics, for FIRE and for
// the hybrid with its damped phase at a coarser step (restored for FIRE and for the output).
TEST_F(Checkpoint, RelaxResumedIsBitIdenticalForEveryMethod) {
  const std::string sheared = scratch.file("sheared.h5");
  run_ok("shear", {"--in", state, "--rate", "3000", "--to", "0.1", "--out", sheared, "--quiet"});
  const std::vector<std::pair<std::string, std::vector<std::string>>> methods{
      {"damped", {"--relax-method", "damped"}},
      {"fire", {"--relax-method", "fire"}},
      {"hybrid",
       {"--relax-method", "hybrid", "--relax-time-step-fraction", "0.1", "--switch-kinetic-ratio",
        "1e-7"}}};
  for (const auto& [method, method_options] : methods) {
    const auto args = [&](const std::string& name) {
      return with({"--in", sheared, "--out", scratch.file(name + method + ".h5"), "--quiet",
                   "--kinetic-tolerance", "1e-11", "--force-tolerance", "1e-6"},
                  method_options);
    };
    run_ok("relax", args("reference"));
    const std::string out = scratch.file("run" + method + ".h5"),
                      checkpoint = out + ".checkpoint.h5";
    const auto checkpointed = with(args("run"), {"--checkpoint-interval", "0.02", "--resume"});
    {
      Running run("relax", checkpointed);
      ASSERT_TRUE(run.wait_for(checkpoint)) << method << ": no checkpoint";
      EXPECT_EQ(run.stop(SIGTERM), 3) << method;
    }
    {
      fs::remove(checkpoint);  // a fresh periodic one, then a kill without warning
      Running run("relax", checkpointed);
      if (run.wait_for(checkpoint)) run.stop(SIGKILL);
      run.wait();
    }
    if (!fs::exists(out)) run_ok("relax", checkpointed);
    expect_same_state(scratch.file("reference" + method + ".h5"), out);
  }
}

// Stopped by SIGTERM at its first checkpoint (on the way to the snapshot), killed by SIGKILL
// once the snapshot is written (in the final relaxation or on the way to the target).
TEST_F(Checkpoint, CompressResumedAcrossSnapshotAndRelaxationIsBitIdentical) {
  const std::string gas = scratch.file("gas.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 250));
  const auto args = [&](const std::string& name) {
    return std::vector<std::string>{"--in",
                                    gas,
                                    "--nu",
                                    "0.70",
                                    "--rate",
                                    "1000",
                                    "--relax",
                                    "--snapshot",
                                    "0.66=" + scratch.file(name + "_snap.h5"),
                                    "--series",
                                    scratch.file(name + "_series.h5"),
                                    "--out",
                                    scratch.file(name + ".h5"),
                                    "--quiet"};
  };
  run_ok("compress", args("reference"));
  const std::string out = scratch.file("run.h5"), checkpoint = out + ".checkpoint.h5";
  const auto checkpointed = with(args("run"), {"--checkpoint-interval", "0.05", "--resume"});
  {
    Running run("compress", checkpointed);
    ASSERT_TRUE(run.wait_for(checkpoint));
    EXPECT_EQ(run.stop(SIGTERM), 3);
  }
  {
    Running run("compress", checkpointed);
    if (run.wait_for(scratch.file("run_snap.h5"))) {
      fs::remove(checkpoint);
      if (run.wait_for(checkpoint)) run.stop(SIGKILL);
    }
    run.wait();
  }
  if (!fs::exists(out)) run_ok("compress", checkpointed);
  expect_same_state(scratch.file("reference.h5"), out);
  expect_same_series(scratch.file("reference_series.h5"), scratch.file("run_series.h5"));
  expect_same_state(scratch.file("reference_snap.h5"), scratch.file("run_snap.h5"));
}

TEST_F(Checkpoint, ACheckpointOfAnotherRunIsRefusedAndResumeWithoutOneStartsOver) {
  const std::string out = scratch.file("run.h5"), plain = scratch.file("plain.h5");
  const auto args = [&](const std::string& rate, const std::string& to) {
    return std::vector<std::string>{"--in", state,   "--to", "0.1",    "--rate",
                                    rate,   "--out", to,     "--quiet"};
  };
  run_ok("shear", with(args("3000", out), {"--resume"}));  // no checkpoint: a plain run
  run_ok("shear", args("3000", plain));
  expect_same_state(plain, out);
  fs::remove(out);
  {
    Running run("shear", with(args("300", out), {"--checkpoint-interval", "0.05"}));
    ASSERT_TRUE(run.wait_for(out + ".checkpoint.h5"));
    EXPECT_EQ(run.stop(SIGTERM), 3);
  }
  const ToolResult refused = run_tool("shear", with(args("3000", out), {"--resume"}));
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(contains(refused.err, "belongs to another run")) << refused.err;
  EXPECT_TRUE(contains(refused.err, out + ".checkpoint.h5")) << refused.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace anisogran::testing
