// Isotropic and deviatoric parts, Eq. (devQ) and Fsgn, against hand-derived values.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "measures/invariants.hpp"

namespace anisogran {
namespace {

Mat3 diagonal(double xx, double yy, double zz) { return Vec3(xx, yy, zz).asDiagonal(); }

Mat3 random_symmetric(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Mat3 a;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a(r, c) = u(rng);
  return 0.5 * (a + a.transpose());
}

TEST(Invariants, ShearReferenceIsMinusStrainRateOfThePath) {
  EXPECT_EQ(undrained_shear_reference(), diagonal(-1, 1, 0));
}

TEST(Invariants, IsotropicPartAndDeviator) {
  const Mat3 q = diagonal(1, 2, 6);
  EXPECT_DOUBLE_EQ(isotropic_part(q), 3.0);
  EXPECT_TRUE(deviator(q).isApprox(diagonal(-2, -1, 3)));
  EXPECT_NEAR(deviator(q).trace(), 0.0, 1e-15);
}

TEST(Invariants, FsgnFollowsYyMinusXx) {
  // Eq. (devQ) on diag(1,2,0): ((1-2)^2 + (2-0)^2 + (0-1)^2)/3 = 2.
  EXPECT_DOUBLE_EQ(deviatoric_sign(diagonal(1, 2, 0)), 1.0);
  EXPECT_DOUBLE_EQ(deviatoric_magnitude(diagonal(1, 2, 0)), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(deviatoric_sign(diagonal(2, 1, 0)), -1.0);
  EXPECT_DOUBLE_EQ(deviatoric_magnitude(diagonal(2, 1, 0)), -std::sqrt(2.0));
}

TEST(Invariants, FsgnWithAnotherReference) {
  const Mat3 axial_z = diagonal(-0.5, -0.5, 1.0);
  EXPECT_DOUBLE_EQ(deviatoric_sign(diagonal(0, 0, 1), axial_z), 1.0);
  EXPECT_DOUBLE_EQ(deviatoric_sign(diagonal(1, 0, 0), axial_z), -1.0);
}

TEST(Invariants, FsgnOfDeviatorOrthogonalToReferenceIsPositive) {
  // H0 : Q = 0 but J2 > 0: the magnitude is kept, with sign +1.
  const Mat3 q = diagonal(1, 1, 4);
  EXPECT_DOUBLE_EQ(deviatoric_sign(q), 1.0);
  EXPECT_DOUBLE_EQ(deviatoric_magnitude(q), std::sqrt(6.0));  // (0 + 9 + 9)/3 = 6
}

TEST(Invariants, ShearPathStrainGivesSqrtTwoTimesAxial) {
  const double axial = 0.013;
  EXPECT_NEAR(deviatoric_magnitude(diagonal(-axial, axial, 0.0)), std::sqrt(2.0) * axial, 1e-17);
}

TEST(Invariants, IsotropicTensorHasNoDeviator) {
  EXPECT_DOUBLE_EQ(deviatoric_magnitude(diagonal(5, 5, 5)), 0.0);
  EXPECT_DOUBLE_EQ(second_deviatoric_invariant(diagonal(5, 5, 5)), 0.0);
}

TEST(Invariants, HandDerivedJ2AndJ3) {
  // diag(0,0,3): deviator diag(-1,-1,2), J2 = (1+1+4)/2 = 3, J3 = 2.
  EXPECT_DOUBLE_EQ(second_deviatoric_invariant(diagonal(0, 0, 3)), 3.0);
  EXPECT_NEAR(third_deviatoric_invariant(diagonal(0, 0, 3)), 2.0, 1e-15);
  // diag(1,2,3): deviator diag(-1,0,1), J3 = 0.
  EXPECT_NEAR(third_deviatoric_invariant(diagonal(1, 2, 3)), 0.0, 1e-15);
}

TEST(Invariants, EqDevQEqualsEigenvalueFormulaWithOffDiagonals) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Mat3 q = random_symmetric(rng);
    ASSERT_GT(std::abs(q(0, 1)) + std::abs(q(1, 2)) + std::abs(q(2, 0)), 0.0);
    const Vec3 d = sorted_eigenvalues(deviator(q));
    const double j2_from_eigenvalues = 0.5 * d.squaredNorm();
    EXPECT_NEAR(second_deviatoric_invariant(q), j2_from_eigenvalues, 1e-13);
    EXPECT_NEAR(std::abs(deviatoric_magnitude(q)), std::sqrt(2.0 * j2_from_eigenvalues), 1e-13);
    EXPECT_DOUBLE_EQ(deviatoric_sign(q), q(1, 1) >= q(0, 0) ? 1.0 : -1.0);
    EXPECT_NEAR(third_deviatoric_invariant(q), d.prod(), 1e-13);
  }
}

TEST(Invariants, SortedEigenvaluesOfRotatedDiagonal) {
  const Mat3 rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Mat3 q = rotation * diagonal(3, -1, 2) * rotation.transpose();
  const Vec3 eigenvalues = sorted_eigenvalues(q);
  EXPECT_NEAR(eigenvalues[0], -1.0, 1e-14);
  EXPECT_NEAR(eigenvalues[1], 2.0, 1e-14);
  EXPECT_NEAR(eigenvalues[2], 3.0, 1e-14);
}

TEST(Invariants, EigenvaluesOfNonFiniteTensorAreAnError) {
  Mat3 q = Mat3::Identity();
  q(1, 2) = q(2, 1) = std::nan("");
  EXPECT_THROW(sorted_eigenvalues(q), Error);
}

}  // namespace
}  // namespace anisogran

namespace anisogran {
namespace {

TEST(PathComponent, EqualsTheMagnitudeAlongThePathAndIgnoresOtherDeviators) {
  const Mat3 along_path = Vec3(-0.3, 0.3, 0.0).asDiagonal();
  EXPECT_NEAR(path_component(along_path), deviatoric_magnitude(along_path), 1e-15);
  EXPECT_NEAR(path_component(Mat3::Identity() * 7.0), 0.0, 1e-15);
  // A deviator orthogonal to H0 (z against x and y): no path component, a finite magnitude.
  const Mat3 orthogonal = Vec3(-1.0, -1.0, 2.0).asDiagonal();
  EXPECT_NEAR(path_component(orthogonal), 0.0, 1e-15);
  EXPECT_GT(std::abs(deviatoric_magnitude(orthogonal)), 1.0);
  // (Q_yy - Q_xx) / sqrt(2) for the undrained path.
  Mat3 q = Mat3::Zero();
  q << 1.0, 0.2, 0.1, 0.2, 4.0, 0.3, 0.1, 0.3, 2.0;
  EXPECT_NEAR(path_component(q), (4.0 - 1.0) / std::sqrt(2.0), 1e-14);
}

}  // namespace
}  // namespace anisogran
