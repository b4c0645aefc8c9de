#include "support/test_support.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace anisogran::testing {

namespace fs = std::filesystem;

ScratchDir::ScratchDir() {
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt) {
    fs::path candidate = fs::temp_directory_path() / ("anisogran-test-" + std::to_string(device()));
    if (fs::create_directory(candidate)) {
      path_ = candidate;
      return;
    }
  }
  throw std::runtime_error("cannot create a scratch folder");
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

static std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

static std::string quote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

static ToolResult run_command(std::string command, const std::vector<std::string>& args);

ToolResult run_tool(const std::string& tool, const std::vector<std::string>& args) {
  return run_command(quote(std::string(ANISOGRAN_BIN_DIR) + "/" + tool), args);
}

ToolResult run_tool_limited(const std::string& tool, const std::vector<std::string>& args,
                            int seconds) {
  return run_command("timeout " + std::to_string(seconds) + " " +
                         quote(std::string(ANISOGRAN_BIN_DIR) + "/" + tool),
                     args);
}

static ToolResult run_command(std::string command, const std::vector<std::string>& args) {
  ScratchDir capture;
  for (const auto& arg : args) command += " " + quote(arg);
  command += " >" + quote(capture.file("out")) + " 2>" + quote(capture.file("err"));
  int status = std::system(command.c_str());
  ToolResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(capture.file("out"));
  result.err = slurp(capture.file("err"));
  return result;
}

namespace {

// An exclusive lock on a file, held for the object's lifetime (closing the file releases it, also
// when `make` throws).
class FileLock {
 public:
  explicit FileLock(const fs::path& path)
      : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0)
      throw std::runtime_error("cannot lock " + path.string());
  }
  ~FileLock() { ::close(fd_); }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

fs::path shared_inputs_root() {
  const char* cache = std::getenv("ANISOGRAN_TEST_CACHE");
  if (cache != nullptr && *cache != '\0') return cache;
  static const ScratchDir local;
  return local.path();
}

}  // namespace

fs::path shared_inputs(const std::string& name, const std::function<void(const fs::path&)>& make) {
  const fs::path root = shared_inputs_root();
  fs::create_directories(root);
  const fs::path folder = root / name;
  const FileLock lock(root / (name + ".lock"));
  if (fs::exists(folder)) return folder;
  // Staged under a name of this process's own: a folder is published complete or not at all.
  const fs::path staging = root / (name + ".partial." + std::to_string(::getpid()));
  fs::remove_all(staging);
  fs::create_directory(staging);
  make(staging);
  // Nothing made, or this test failed: nothing to share, so the next process makes its own.
  if (fs::is_empty(staging) || ::testing::Test::HasFailure()) return staging;
  fs::rename(staging, folder);
  return folder;
}

std::string source_path(const std::string& relative) {
  return (fs::path(ANISOGRAN_SOURCE_DIR) / relative).string();
}

}  // namespace anisogran::testing
