#include "support/test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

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

std::string source_path(const std::string& relative) {
  return (fs::path(ANISOGRAN_SOURCE_DIR) / relative).string();
}

}  // namespace anisogran::testing
