// Helpers shared by the test suites: scratch folders and running the built tools.
#pragma once

#include <filesystem>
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

// Path of a file under the source tree (e.g. "config/scenes/paper.yaml").
std::string source_path(const std::string& relative);

}  // namespace anisogran::testing
