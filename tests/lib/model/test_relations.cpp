// The relations of section 4.3 against closed forms and each other.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/model/synthetic_data.hpp"
#include "model/relations.hpp"

namespace anisogran::model {
namespace {

const testing::SyntheticTruth truth;

TEST(Relations, BulkModulusIsTheDerivativeOfThePressureAlongTheBranch) {
  // Eq. (B) = dP*/d(-eps_v) with F_v following Eq. (Fveqn), -eps_v = ln(nu/nu_c), for the
  // linear law's P* ~ x (the paper's) and Hertz's P* ~ x^(3/2).
  for (const double beta : {1.0, 1.5}) {
    BulkParameters bulk = truth.bulk;
    bulk.pressure_exponent = beta;
    for (double nu : {0.67, 0.711, 0.8}) {
      const double h = 1e-5;
      const auto pressure = [&](double x) {
        const double v = bulk.jamming_volume_fraction * std::exp(x);
        return compression_pressure(bulk, isotropic_fabric(truth.compression, v), v);
      };
      const double x = strain_from_jamming(nu, bulk.jamming_volume_fraction);
      const double numerical = (pressure(x + h) - pressure(x - h)) / (2 * h);
      const double analytic = bulk_modulus(bulk, isotropic_fabric(truth.compression, nu), nu,
                                           isotropic_fabric_log_slope(truth.compression, nu));
      EXPECT_NEAR(analytic, numerical, 1e-7 * analytic) << "beta " << beta << " nu " << nu;
    }
  }
}

TEST(Relations, HertzPressureGrowsAsTheThreeHalvesPowerOfTheStrain) {
  BulkParameters hertz = truth.bulk;
  hertz.pressure_exponent = 1.5;
  const double nu = 0.711, x = strain_from_jamming(nu, hertz.jamming_volume_fraction);
  EXPECT_NEAR(compression_pressure(hertz, 4.5, nu),
              compression_pressure(truth.bulk, 4.5, nu) * std::sqrt(x), 1e-15);
  EXPECT_EQ(strain_power(-0.01, 1.0), -0.01);  // the linear law's relation below nu_c as before
  EXPECT_TRUE(std::isnan(compression_pressure(hertz, 4.5, 0.6)));
}

TEST(Relations, BulkModulusAtJammingIsThePapersMinimum) {
  // B^min = p0 F_v^min / (g3 nu_c) with the paper's numbers is 0.22.
  const BulkParameters paper{0.0425, 0.2, 0.658, 1.22};
  EXPECT_NEAR(bulk_modulus(paper, 4.2, 0.658, 3.0), 0.2224, 1e-4);
}

TEST(Relations, InitialShearRatioSaturates) {
  const ShearModulusParameters g{0.51, 4.2, 1.9, 130};
  EXPECT_DOUBLE_EQ(initial_shear_to_bulk_ratio(g, 4.2), 0.0);
  EXPECT_NEAR(initial_shear_to_bulk_ratio(g, 100.0), 0.51, 1e-12);
  EXPECT_NEAR(initial_shear_to_bulk_ratio(g, 4.2 + 1.9), 0.51 * (1 - std::exp(-1.0)), 1e-15);
  // Eq. (G) reduces the ratio by g_I sigma*_dev F_dev, even in sign of both.
  EXPECT_DOUBLE_EQ(octahedral_shear_modulus(g, 2.0, 6.1, 0.001, 0.1),
                   2.0 * (initial_shear_to_bulk_ratio(g, 6.1) - 130 * 0.0001));
  EXPECT_DOUBLE_EQ(octahedral_shear_modulus(g, 2.0, 6.1, -0.001, -0.1),
                   octahedral_shear_modulus(g, 2.0, 6.1, 0.001, 0.1));
}

TEST(Relations, CompressionBranch) {
  const CompressionRelations& c = truth.compression;
  EXPECT_DOUBLE_EQ(corrected_coordination_number(c, c.jamming_volume_fraction), 6.0);
  EXPECT_DOUBLE_EQ(rattler_fraction(c, c.jamming_volume_fraction), 0.13);
  // F_v at jamming: g3 nu_c C0 (1 - phi_c) = 4.19 with the paper's numbers.
  EXPECT_NEAR(isotropic_fabric(c, c.jamming_volume_fraction), 1.22 * 0.658 * 6 * 0.87, 1e-12);
  EXPECT_TRUE(std::isnan(corrected_coordination_number(c, 0.65)));  // below jamming
  const double nu = 0.75, h = 1e-6;
  const double numerical =
      nu * (std::log(isotropic_fabric(c, nu + h)) - std::log(isotropic_fabric(c, nu - h))) /
      (2 * h);
  EXPECT_NEAR(isotropic_fabric_log_slope(c, nu), numerical, 1e-7);
}

TEST(Relations, SaturatingGrowthAndDecay) {
  EXPECT_DOUBLE_EQ(saturating_growth({0.124, 0.01, 40.04}, 0.0), 0.01);
  EXPECT_NEAR(saturating_growth({0.124, 0.01, 40.04}, 1.0), 0.124, 1e-15);
  EXPECT_DOUBLE_EQ(volume_fraction_decay({0.2, 3.0, 0.658}, 0.658), 0.2);
  EXPECT_DOUBLE_EQ(volume_fraction_decay({0.2, 3.0, 0.658}, 0.658 * 1.1), 0.2 * std::exp(-0.3));
}

// The paper's F_v^min = 4.2 "with nu_c = 0.658, C* = 6, and phi_r = phi_c = 0.13" (g3 = 1.22), and
// at the branch's own nu_c the jamming fabric is Eq. (Fveqn) there.
TEST(Relations, JammingFabricIsEquationFveqnAtJamming) {
  EXPECT_NEAR(jamming_fabric(truth.compression, 0.658), 1.22 * 0.658 * 6.0 * 0.87, 1e-12);
  EXPECT_NEAR(jamming_fabric(truth.compression, 0.658), 4.2, 0.02);
  const double nu_c = truth.compression.jamming_volume_fraction;
  EXPECT_NEAR(jamming_fabric(truth.compression, nu_c), isotropic_fabric(truth.compression, nu_c),
              1e-12);
}

}  // namespace
}  // namespace anisogran::model
