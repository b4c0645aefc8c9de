// Running LAMMPS from the tests of label `lammps`.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {

inline bool have_lmp() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

// The numbers of the first line after the line that starts with `header`.
inline std::vector<double> numbers_after(const std::string& text, const std::string& header) {
  std::vector<double> values;
  const auto lines = lines_of(text);
  for (std::size_t k = 0; k + 1 < lines.size(); ++k)
    if (lines[k].rfind(header, 0) == 0) {
      std::istringstream in(lines[k + 1]);
      for (double v; in >> v;) values.push_back(v);
      break;
    }
  return values;
}

// Runs `lmp -in <input>` in dir (a test failure if it fails) and returns its log.
inline std::string run_lmp(const ScratchDir& dir, const std::string& input) {
  const std::string log = dir.file("log.lammps");
  const std::string command =
      "cd '" + dir.path().string() + "' && lmp -in " + input + " -log '" + log + "' -screen none";
  EXPECT_EQ(std::system(command.c_str()), 0) << file_bytes(log);
  return file_bytes(log);
}

}  // namespace anisogran::testing
