#include "measures/invariants.hpp"

#include <cmath>
#include <sstream>

namespace anisogran {

Mat3 undrained_shear_reference() { return Vec3(-1.0, 1.0, 0.0).asDiagonal(); }

double isotropic_part(const Mat3& q) { return q.trace() / 3.0; }

Mat3 deviator(const Mat3& q) { return q - isotropic_part(q) * Mat3::Identity(); }

double second_deviatoric_invariant(const Mat3& q) {
  const Mat3 d = deviator(q);
  return 0.5 * d.cwiseProduct(d).sum();
}

double third_deviatoric_invariant(const Mat3& q) { return deviator(q).determinant(); }

double deviatoric_sign(const Mat3& q, const Mat3& reference) {
  return reference.cwiseProduct(q).sum() >= 0.0 ? 1.0 : -1.0;
}

double deviatoric_magnitude(const Mat3& q, const Mat3& reference) {
  // Eq. (devQ), with the printed (Q_zz - Q_zz)^2 read as (Q_zz - Q_xx)^2 (docs/paper_notes.md).
  const double xx_yy = q(0, 0) - q(1, 1);
  const double yy_zz = q(1, 1) - q(2, 2);
  const double zz_xx = q(2, 2) - q(0, 0);
  const double off_diagonal = q(0, 1) * q(0, 1) + q(1, 2) * q(1, 2) + q(2, 0) * q(2, 0);
  const double two_j2 = (xx_yy * xx_yy + yy_zz * yy_zz + zz_xx * zz_xx + 6.0 * off_diagonal) / 3.0;
  return deviatoric_sign(q, reference) * std::sqrt(two_j2);
}

Vec3 sorted_eigenvalues(const Mat3& q) {
  if (!q.allFinite()) {
    std::ostringstream message;
    message << "eigenvalues: tensor has a non-finite component:\n" << q;
    throw Error(message.str());
  }
  // SelfAdjointEigenSolver reads the lower triangle and returns eigenvalues in ascending order.
  return Eigen::SelfAdjointEigenSolver<Mat3>(q, Eigen::EigenvaluesOnly).eigenvalues();
}

double path_component(const Mat3& q, const Mat3& reference) {
  return deviator(q).cwiseProduct(reference).sum() / reference.norm();
}

}  // namespace anisogran
