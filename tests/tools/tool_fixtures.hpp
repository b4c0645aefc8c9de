// Inputs shared by the tests of generate, measure, compress, relax and shear: small packings made
// by running the built tools (so every test also exercises the real pipeline), and helpers that
// read what the tools wrote.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/series.hpp"
#include "core/state_io.hpp"
#include "measures/packing.hpp"
#include "support/test_support.hpp"

namespace anisogran::testing {

// Runs a tool and fails the current test (fatally in the caller via ASSERT_NO_FATAL_FAILURE)
// when it does not exit 0.
inline ToolResult run_ok(const std::string& tool, const std::vector<std::string>& args) {
  const ToolResult r = run_tool(tool, args);
  EXPECT_EQ(r.exit_code, 0) << tool << " failed:\n" << r.err;
  return r;
}

inline bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

// Lines of a text, without the final empty one.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// generate --n N --w W --nu NU --seed SEED --out PATH --quiet
inline void make_gas(const std::string& path, int n, double w = 3.0, double nu = 0.3,
                     int seed = 1) {
  run_ok("generate",
         {"--n", std::to_string(n), "--w", std::to_string(w), "--nu", std::to_string(nu), "--seed",
          std::to_string(seed), "--out", path, "--quiet"});
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
}

// A gas of n spheres (w = 3) compressed to nu at rate 1000/s (quasi-static enough for the
// jamming transition of a small packing) and, if relaxed, FIRE-relaxed at the end. nu = 0.70
// is well above jamming (nu_c ~ 0.65 for w = 3), so the relaxation converges.
inline void make_compressed(const std::string& dir_prefix, const std::string& path, int n,
                            double nu = 0.70, bool relaxed = true, int seed = 1) {
  const std::string gas = dir_prefix + "-gas.h5";
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, n, 3.0, 0.3, seed));
  std::vector<std::string> args{"--in", gas,     "--nu", std::to_string(nu), "--rate",
                                "1000", "--out", path,   "--quiet"};
  if (relaxed)
    for (const char* word : {"--relax", "--relax-method", "fire"}) args.emplace_back(word);
  run_ok("compress", args);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
}

// make_compressed's packing made once per ctest run (shared_inputs), with its sidecar: the path
// of NAME/NAME.h5, which the tests only read.
inline std::string shared_compressed(const std::string& name, int n, double nu = 0.70,
                                     bool relaxed = true) {
  const auto make = [&](const std::filesystem::path& folder) {
    ScratchDir gas;
    make_compressed(gas.file("p"), (folder / (name + ".h5")).string(), n, nu, relaxed);
  };
  return (shared_inputs(name, make) / (name + ".h5")).string();
}

// A fixture with one dense, unrelaxed packing (150 spheres compressed to nu = 0.70: contacts, and
// velocities that the dashpot sees), made once per ctest run, and a scratch folder per test.
class DensePackingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dense_ = shared_compressed("dense", 150, 0.70, false); }
  static std::string dense() { return dense_; }
  inline static std::string dense_;
  ScratchDir dir;
};

// measure --in PATH --out <tmp>: the one-row series as column -> value.
inline std::map<std::string, double> measure_file(const std::string& path) {
  ScratchDir scratch;
  const std::string out = scratch.file("m.h5");
  std::map<std::string, double> values;
  const ToolResult r = run_tool("measure", {"--in", path, "--out", out, "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return values;
  const Series series = read_series_hdf5(out);
  EXPECT_EQ(series.rows(), 1u);
  for (std::size_t c = 0; c < series.names.size(); ++c)
    values[series.names[c]] = series.columns[c].at(0);
  return values;
}

// tests/tools/check_xdmf.py on a state's sidecar (Debian's python3, with h5py): 0 when its XML
// and every dataset it names are right; with fields, the contact count and stress must be there.
inline int check_xdmf(const std::string& sidecar, bool fields = true) {
  const std::string command = "/usr/bin/python3 " + source_path("tests/tools/check_xdmf.py") +
                              " '" + sidecar + "'" + (fields ? " --fields" : "");
  return WEXITSTATUS(std::system(command.c_str()));
}

inline double max_relative_spread(const std::vector<double>& values) {
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  return (*high - *low) / std::abs(values.front());
}

}  // namespace anisogran::testing
