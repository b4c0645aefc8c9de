// Helpers shared by the test suites: scratch folders and running the built tools.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace anisogran::testing {

// A fresh, empty folder under the system temporary folder, removed on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

struct ToolResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs bin/<tool> with the given arguments (no shell quoting needed for plain words).
ToolResult run_tool(const std::string& tool, const std::vector<std::string>& args);
// The same under coreutils `timeout`: killed after `seconds` (exit code 124), so a hang is a
// failed check rather than a stuck test.
ToolResult run_tool_limited(const std::string& tool, const std::vector<std::string>& args,
                            int seconds);

// A folder of test inputs made once per ctest run and shared by its test processes (CTest runs
// every TEST in a process of its own, so a suite's SetUpTestSuite would otherwise rebuild them
// for each). Under CTest, ANISOGRAN_TEST_CACHE names a folder that the fixture test_cache empties
// at the start of every run, so no input outlives the build that made it: the first process
// that asks for `name` calls `make` on an empty staging folder, which is published as
// ANISOGRAN_TEST_CACHE/name unless it stays empty or the current test has a failure (then the
// staging folder is returned, and the next process makes its own); processes asking meanwhile
// wait for it (a file lock). Without the variable (a suite run by hand) `make` runs once per
// process, in a scratch folder.
std::filesystem::path shared_inputs(const std::string& name,
                                    const std::function<void(const std::filesystem::path&)>& make);

// Path of a file under the source tree (e.g. "config/scenes/paper.yaml").
std::string source_path(const std::string& relative);

}  // namespace anisogran::testing
