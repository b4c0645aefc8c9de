// Basic vocabulary types shared by every part of anisogran.
#pragma once

#include <Eigen/Dense>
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

}  // namespace anisogran
