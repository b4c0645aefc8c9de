// Command-line conventions shared by every tool (CLI11, which only the app layer links):
//   --in FILE, --out FILE, --scene FILE (tools that simulate), --seed, --threads, --quiet.
// Exit codes (docs/errors.md): 0 success; 2 anything wrong on the command line, found by CLI11
// or by the tool before any work (a value out of range, a missing input file, an output that
// cannot be written or that clashes with another path: UsageError); 1 a run-time failure (a
// broken input file, an unstable run, a failed write). Errors are one line,
// "<tool>: error: <message>", the tool named once.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "core/types.hpp"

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

// Validators whose messages say what is expected ("expected a number > 0, got '0'"), instead of
// CLI11's ranges up to DBL_MAX. Each also refuses NaN and infinities.
const CLI::Validator& positive_number();
const CLI::Validator& non_negative_number();
// 0 < x < 1, e.g. a volume fraction.
const CLI::Validator& open_unit_interval();

// Parses and runs body, mapping exceptions to one-line messages and exit codes. Before parsing,
// every floating-point option of app gets a check that refuses NaN and infinities and every
// unsigned one a check that refuses a minus sign (CLI11 would wrap -5 to 2^64 - 5) and a number
// past 2^64 - 1 (which it would clamp), and every signed one a check that refuses a number past
// the 64-bit range (also clamped). Applies
// --threads.
int run_tool_main(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

// Message on stderr unless quiet.
void info(const CommonOptions& options, const std::string& message);

}  // namespace anisogran
