// Command-line conventions shared by every tool (CLI11):
//   --in FILE, --out FILE, --scene FILE (tools that simulate), --seed, --threads, --quiet.
// Exit codes: 0 success; 1 a run-time failure (bad input file, unstable run);
// 2 a usage error (bad option). Errors are printed as "<tool>: error: <message>".
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace anisogran {

struct CommonOptions {
  std::string in;
  std::string out;
  std::string scene;
  unsigned long long seed = 1;
  int threads = 0;  // 0: as many as OMP_NUM_THREADS / cores allow
  bool quiet = false;
};

enum class Needs { in = 1, out = 2, scene = 4, seed = 8 };
constexpr int operator|(Needs a, Needs b) { return static_cast<int>(a) | static_cast<int>(b); }
constexpr int operator|(int a, Needs b) { return a | static_cast<int>(b); }

// Adds the shared options the tool needs (a bit set of Needs); --threads and
// --quiet are always added.
void add_common_options(CLI::App& app, CommonOptions& options, int needs);

// Parses, applies --threads, runs body, and maps exceptions to messages and exit codes.
int run_tool_main(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

// Message on stderr unless quiet.
void info(const CommonOptions& options, const std::string& message);

}  // namespace anisogran
