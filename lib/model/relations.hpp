// The paper's relations between the elastic moduli, the fabric and the stress
// (section 4.3), and the empirical compression-branch and shear-evolution
// relations the model of section 5 needs. All quantities non-dimensional:
// P* and sigma*_dev are scaled by k* = k / (2 <r>), as are the moduli.
#pragma once

namespace anisogran::model {

// Volumetric strain relative to jamming on a path at volume fraction nu:
// -eps_v = ln(nu / nu_c) (true strain, compression positive), the variable of Eq. (B).
double strain_from_jamming(double volume_fraction, double jamming_volume_fraction);

// Compression branch (section 2.1, Refs. Imole 2013, Kumar 2013):
//   C*    = C0 + C1 (nu/nu_c - 1)^alpha
//   phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
//   F_v   = g3 nu C* (1 - phi_r)                       Eq. (Fveqn)
struct CompressionRelations {
  double jamming_volume_fraction = 0;  // nu_c of the compression branch
  double coordination_at_jamming = 0;  // C0
  double coordination_growth = 0;      // C1
  double coordination_exponent = 0;    // alpha
  double rattlers_at_jamming = 0;      // phi_c
  double rattler_decay = 0;            // phi_v
  double g3 = 0;                       // weighted moment of the size distribution
};
double corrected_coordination_number(const CompressionRelations& c, double volume_fraction);
double rattler_fraction(const CompressionRelations& c, double volume_fraction);
double isotropic_fabric(const CompressionRelations& c, double volume_fraction);
// F_v at the jamming transition, Eq. (Fveqn) with C* = C0 and phi_r = phi_c: g3 nu_c C0 (1 - phi_c)
// ("F_v^min", section 4.3), at a given nu_c (the branch's own, or the nu_c of Eq. (B)).
double jamming_fabric(const CompressionRelations& c, double jamming_volume_fraction);
// d ln F_v / d(-eps_v) = nu d ln F_v / d nu, from Eq. (Fveqn) and the two fits above
// (analytic). This is the fabric term of Eq. (B) and the rate at which F_v
// follows a volumetric strain in the incremental model.
double isotropic_fabric_log_slope(const CompressionRelations& c, double volume_fraction);

// Eq. (B) (Goncu et al. 2010) and its integral along the compression branch, for a contact law
// whose force grows as delta^beta (the law's elastic_exponent(): beta = 1 for the paper's linear
// springs, where these are the paper's equations; 3/2 for Hertz, where P* ~ F_v x^(3/2) near
// jamming since the mean overlap grows as x; docs/model.md).
struct BulkParameters {
  double p0 = 0;
  double gamma_p = 0;
  double jamming_volume_fraction = 0;  // nu_c
  double g3 = 0;
  double pressure_exponent = 1;  // beta
};
// Eq. (B): B = p0 F_v/(g3 nu_c) x^(beta-1) [beta - (beta+1) gamma_p x + x (1 - gamma_p x)
// dlnF_v/dx], x = -eps_v; for beta = 1 the paper's [1 - 2 gamma_p x + x (1 - gamma_p x) dlnF_v/dx].
double bulk_modulus(const BulkParameters& b, double isotropic_fabric, double volume_fraction,
                    double fabric_log_slope);
// P* = p0 F_v/(g3 nu_c) x^beta (1 - gamma_p x): the pressure whose derivative with
// respect to x, F_v following the branch, is Eq. (B). Fits nu_c on the branch. NaN below
// nu_c for beta != 1 (outside the relation's domain, as C*'s fractional power).
double compression_pressure(const BulkParameters& b, double isotropic_fabric,
                            double volume_fraction);
// x^exponent, exactly x (also for x < 0) when the exponent is 1.
double strain_power(double x, double exponent);

// Eq. (A_1) with a = a_I gives A_1, Eq. (A_2) with a = a_II gives A_2: A = a B F_dev.
double anisotropy_modulus(double coefficient, double bulk_modulus, double deviatoric_fabric);

struct ShearModulusParameters {
  double ratio_max = 0;     // (G/B)_max
  double fabric_min = 0;    // F_v^min (jamming)
  double fabric_scale = 0;  // F_v^alpha
  double g_I = 0;
};
// Eq. (iso_GB), with the paper's sign typo fixed (docs/paper_notes.md), so that the
// ratio saturates at (G/B)_max for large F_v:
//   (G/B)_ini = (G/B)_max [1 - exp(-(F_v - F_v^min)/F_v^alpha)].
double initial_shear_to_bulk_ratio(const ShearModulusParameters& g, double isotropic_fabric);
// Eq. (G): Goct = B [(G/B)_ini - g_I sigma*_dev F_dev].
double octahedral_shear_modulus(const ShearModulusParameters& g, double bulk_modulus,
                                double isotropic_fabric, double scaled_deviatoric_stress,
                                double deviatoric_fabric);

// Growth from q0 to the saturation q_max along monotonic shear,
//   q(eps_dev) = q_max - (q_max - q0) exp(-rate eps_dev),
// the paper's description of F_dev (rate beta_F) and of s_dev (Fig. fdev, tau).
struct SaturatingGrowth {
  double saturation = 0;  // q_max (F_dev^max, s_dev^max)
  double initial = 0;     // q0
  double rate = 0;        // beta
};
double saturating_growth(const SaturatingGrowth& g, double deviatoric_strain);

// Dependence of s_dev^max, F_dev^max, beta_F on the volume fraction (section 5,
// Refs. Imole 2013, Kumar 2013): q(nu) = q_c exp(-decay (nu/nu_c - 1)).
struct VolumeFractionDecay {
  double at_jamming = 0;  // q_c
  double decay = 0;
  double jamming_volume_fraction = 0;  // nu_c, fixed from the bulk-modulus fit
};
double volume_fraction_decay(const VolumeFractionDecay& d, double volume_fraction);

}  // namespace anisogran::model
