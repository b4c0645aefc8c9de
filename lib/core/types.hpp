// Basic vocabulary types shared by every part of anisogran.
#pragma once

#include <Eigen/Dense>
#include <charconv>
#include <stdexcept>
#include <string>

namespace anisogran {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Every user-facing failure is an Error whose message names the file or
// option, the offending value and what was expected. Tools print what() and
// exit with a non-zero code.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// A run stopped by SIGINT or SIGTERM at a safe point (engine/checkpoint.hpp), after its final
// checkpoint: the tools exit with kInterruptedExitCode (docs/errors.md).
class Interrupted : public Error {
 public:
  using Error::Error;
};
inline constexpr int kInterruptedExitCode = 3;

// A command-line error found by the tool or the library (a value out of range, an output that
// cannot be written, an unreachable rate): exit code 2, like the command-line parser's own checks
// (docs/errors.md).
class UsageError : public Error {
 public:
  using Error::Error;
};

// The shortest text that reads back as the same double ("1e-08", "0.4"), for attributes and
// messages (std::to_string prints six decimals: 1e-8 -> "0.000000").
inline std::string exact_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace anisogran
