#include "model/relations.hpp"

#include <cmath>

namespace anisogran::model {

double strain_from_jamming(double volume_fraction, double jamming_volume_fraction) {
  return std::log(volume_fraction / jamming_volume_fraction);
}

namespace {
double distance_from_jamming(const CompressionRelations& c, double volume_fraction) {
  return volume_fraction / c.jamming_volume_fraction - 1.0;
}
}  // namespace

double corrected_coordination_number(const CompressionRelations& c, double volume_fraction) {
  // A fractional power of a negative distance is NaN: below jamming the
  // relation does not apply, and fits treat NaN as out of the domain.
  return c.coordination_at_jamming +
         c.coordination_growth *
             std::pow(distance_from_jamming(c, volume_fraction), c.coordination_exponent);
}

double rattler_fraction(const CompressionRelations& c, double volume_fraction) {
  return c.rattlers_at_jamming *
         std::exp(-c.rattler_decay * distance_from_jamming(c, volume_fraction));
}

double isotropic_fabric(const CompressionRelations& c, double volume_fraction) {
  // Eq. (Fveqn)
  return c.g3 * volume_fraction * corrected_coordination_number(c, volume_fraction) *
         (1.0 - rattler_fraction(c, volume_fraction));
}

double jamming_fabric(const CompressionRelations& c, double jamming_volume_fraction) {
  // Eq. (Fveqn) at jamming
  return c.g3 * jamming_volume_fraction * c.coordination_at_jamming * (1.0 - c.rattlers_at_jamming);
}

double isotropic_fabric_log_slope(const CompressionRelations& c, double volume_fraction) {
  // ln F_v = ln g3 + ln nu + ln C* + ln(1 - phi_r); multiply d/dnu by nu.
  const double y = distance_from_jamming(c, volume_fraction);
  const double coordination = corrected_coordination_number(c, volume_fraction);
  const double coordination_slope = c.coordination_growth * c.coordination_exponent *
                                    std::pow(y, c.coordination_exponent - 1.0) /
                                    c.jamming_volume_fraction;
  const double rattlers = rattler_fraction(c, volume_fraction);
  const double rattler_slope = -c.rattler_decay * rattlers / c.jamming_volume_fraction;
  return 1.0 + volume_fraction * coordination_slope / coordination -
         volume_fraction * rattler_slope / (1.0 - rattlers);
}

double strain_power(double x, double exponent) {
  return exponent == 1.0 ? x : std::pow(x, exponent);
}

double bulk_modulus(const BulkParameters& b, double isotropic_fabric, double volume_fraction,
                    double fabric_log_slope) {
  const double x = strain_from_jamming(volume_fraction, b.jamming_volume_fraction);
  const double beta = b.pressure_exponent;
  const double growth = beta == 1.0 ? 1.0 : std::pow(x, beta - 1.0);
  // Eq. (B), d/dx of compression_pressure with F_v following the branch
  return b.p0 * isotropic_fabric / (b.g3 * b.jamming_volume_fraction) * growth *
         (beta - (beta + 1.0) * b.gamma_p * x + x * (1.0 - b.gamma_p * x) * fabric_log_slope);
}

double compression_pressure(const BulkParameters& b, double isotropic_fabric,
                            double volume_fraction) {
  const double x = strain_from_jamming(volume_fraction, b.jamming_volume_fraction);
  return b.p0 * isotropic_fabric / (b.g3 * b.jamming_volume_fraction) *
         strain_power(x, b.pressure_exponent) * (1.0 - b.gamma_p * x);
}

double anisotropy_modulus(double coefficient, double bulk_modulus, double deviatoric_fabric) {
  // Eq. (A_1), Eq. (A_2)
  return coefficient * bulk_modulus * deviatoric_fabric;
}

double initial_shear_to_bulk_ratio(const ShearModulusParameters& g, double isotropic_fabric) {
  // Eq. (iso_GB), exponent sign fixed (docs/paper_notes.md)
  return g.ratio_max * (1.0 - std::exp(-(isotropic_fabric - g.fabric_min) / g.fabric_scale));
}

double octahedral_shear_modulus(const ShearModulusParameters& g, double bulk_modulus,
                                double isotropic_fabric, double scaled_deviatoric_stress,
                                double deviatoric_fabric) {
  // Eq. (G)
  return bulk_modulus * (initial_shear_to_bulk_ratio(g, isotropic_fabric) -
                         g.g_I * scaled_deviatoric_stress * deviatoric_fabric);
}

double saturating_growth(const SaturatingGrowth& g, double deviatoric_strain) {
  return g.saturation - (g.saturation - g.initial) * std::exp(-g.rate * deviatoric_strain);
}

double volume_fraction_decay(const VolumeFractionDecay& d, double volume_fraction) {
  return d.at_jamming * std::exp(-d.decay * (volume_fraction / d.jamming_volume_fraction - 1.0));
}

}  // namespace anisogran::model
