// Synthetic compression, probe and shear series generated from known
// parameters with the library's own relations, plus Gaussian noise, for the
// parameter-recovery tests of lib/model and of the fit and predict tools.
#pragma once

#include <random>
#include <vector>

#include "core/series.hpp"
#include "model/calibration.hpp"
#include "model/relations.hpp"

namespace anisogran::testing {

struct SyntheticTruth {
  model::CompressionRelations compression{0.658, 6.0, 8.5, 0.58, 0.13, 15.0, 1.22};
  model::BulkParameters bulk{0.0425, 0.2, 0.658, 1.22};
  double a_I = 1.0;
  double a_II = 1.0;
  model::ShearModulusParameters shear{0.51, 4.2, 1.9, 130.0};
  // s_dev^max, F_dev^max, beta_F vs nu; 0.167, 0.124, 40.04 at nu = 0.711 as in the paper.
  model::VolumeFractionDecay stress_ratio_max{0.167 * std::exp(-1.5 * (0.711 / 0.658 - 1)), -1.5,
                                              0.658};
  model::VolumeFractionDecay fabric_max{0.124 * std::exp(3.0 * (0.711 / 0.658 - 1)), 3.0, 0.658};
  model::VolumeFractionDecay fabric_rate{40.04 * std::exp(2.0 * (0.711 / 0.658 - 1)), 2.0, 0.658};
  double stress_ratio_rate = 60.0;
  // An anisotropy of the fabric off the shear path, 3 off_path_fabric diag(1, 1, -2)/sqrt(6)
  // beside the path's F_dev diag(-1, 1, 0)/sqrt(2): the moduli follow the path component, and
  // the magnitude sqrt(F_dev^2 + off_path_fabric^2) misreads them (a preparation's random
  // anisotropy at small N).
  double off_path_fabric = 0.0;
  std::vector<double> volume_fractions{0.69, 0.711, 0.75, 0.78, 0.812};
};

class SyntheticData {
 public:
  SyntheticData(unsigned seed, double relative_noise) : random_(seed), noise_(relative_noise) {}

  // Loading to 0.82 then unloading to 0.64 (two branches in one file); every row in equilibrium
  // (E_kin = 0, E_el = 1 J).
  Series compression(const SyntheticTruth& t) {
    Series s = series({column::volume_fraction, column::scaled_pressure,
                       column::coordination_number, column::corrected_coordination_number,
                       column::rattler_fraction, column::isotropic_fabric,
                       column::deviatoric_fabric, column::kinetic_energy, column::elastic_energy});
    std::vector<double> nu;
    for (int i = 0; i <= 60; ++i) nu.push_back(0.66 + 0.16 * i / 60.0);
    for (int i = 60; i >= 0; --i) nu.push_back(0.665 + 0.155 * i / 60.0);
    for (double v : nu) {
      const double c = model::corrected_coordination_number(t.compression, v) * noisy();
      const double r = model::rattler_fraction(t.compression, v) * noisy();
      const double f = model::isotropic_fabric(t.compression, v) * noisy();
      const double p =
          model::compression_pressure(t.bulk, model::isotropic_fabric(t.compression, v), v) *
          noisy();
      s.append_row({v, p, c * (1 - r), c, r, f, 0.0, 0.0, 1.0});
    }
    return s;
  }

  // Probed states along the shear path at one nu, with the fabric and stress tensors of the
  // measurement (k* = 1 Pa) whose path components are F_dev and sigma*_dev.
  Series moduli(const SyntheticTruth& t, double nu) {
    Series s = series({column::deviatoric_strain,
                       column::volume_fraction,
                       column::isotropic_fabric,
                       column::deviatoric_fabric,
                       column::scaled_pressure,
                       column::scaled_deviatoric_stress,
                       column::bulk_modulus,
                       column::first_anisotropy_modulus,
                       column::second_anisotropy_modulus,
                       column::octahedral_shear_modulus,
                       column::fabric_xx,
                       column::fabric_yy,
                       column::fabric_zz,
                       column::fabric_xy,
                       column::fabric_yz,
                       column::fabric_zx,
                       column::stress_xx,
                       column::stress_yy,
                       column::stress_zz,
                       column::stress_xy,
                       column::stress_yz,
                       column::stress_zx,
                       column::stiffness_scale});
    for (double e : {0.0, 0.002, 0.005, 0.01, 0.02, 0.04, 0.07, 0.1, 0.15, 0.2, 0.3}) {
      const double fv = model::isotropic_fabric(t.compression, nu);
      const double p = model::compression_pressure(t.bulk, fv, nu);
      const double fdev = fabric(t, nu, e);
      const double sigma = stress_ratio(t, nu, e) * p;
      const double b =
          model::bulk_modulus(t.bulk, fv, nu, model::isotropic_fabric_log_slope(t.compression, nu));
      const double a = fdev / std::sqrt(2.0), off = t.off_path_fabric / std::sqrt(6.0);
      const double s_path = sigma / std::sqrt(2.0);
      s.append_row({e,
                    nu,
                    fv,
                    std::hypot(fdev, t.off_path_fabric),
                    p,
                    sigma,
                    b * noisy(),
                    model::anisotropy_modulus(t.a_I, b, fdev) * noisy(),
                    model::anisotropy_modulus(t.a_II, b, fdev) * noisy(),
                    model::octahedral_shear_modulus(t.shear, b, fv, sigma, fdev) * noisy(),
                    fv / 3 - a + off,
                    fv / 3 + a + off,
                    fv / 3 - 2 * off,
                    0.0,
                    0.0,
                    0.0,
                    p - s_path,
                    p + s_path,
                    p,
                    0.0,
                    0.0,
                    0.0,
                    1.0});
    }
    return s;
  }

  Series shear(const SyntheticTruth& t, double nu) {
    Series s = series({column::deviatoric_strain, column::volume_fraction, column::scaled_pressure,
                       column::scaled_deviatoric_stress, column::stress_ratio,
                       column::isotropic_fabric, column::deviatoric_fabric});
    const double fv = model::isotropic_fabric(t.compression, nu);
    const double p = model::compression_pressure(t.bulk, fv, nu);
    for (int i = 0; i <= 200; ++i) {
      const double e = 0.4 * i / 200.0;
      const double ratio = stress_ratio(t, nu, e) + absolute(0.002);
      s.append_row({e, nu, p, ratio * p, ratio, fv, fabric(t, nu, e) + absolute(0.002)});
    }
    return s;
  }

  static double fabric(const SyntheticTruth& t, double nu, double e) {
    return model::saturating_growth({model::volume_fraction_decay(t.fabric_max, nu), 0.005,
                                     model::volume_fraction_decay(t.fabric_rate, nu)},
                                    e);
  }
  static double stress_ratio(const SyntheticTruth& t, double nu, double e) {
    return model::saturating_growth(
        {model::volume_fraction_decay(t.stress_ratio_max, nu), 0.0, t.stress_ratio_rate}, e);
  }

 private:
  static Series series(const std::vector<std::string>& names) {
    Series s;
    for (const auto& name : names) {
      const bool energy = name == column::kinetic_energy || name == column::elastic_energy;
      const bool stress = name == column::stress_xx || name == column::stress_yy ||
                          name == column::stress_zz || name == column::stress_xy ||
                          name == column::stress_yz || name == column::stress_zx ||
                          name == column::stiffness_scale;
      s.add_column(name, energy ? "J" : stress ? "Pa" : "1");
    }
    return s;
  }
  double noisy() { return 1.0 + noise_ * gauss_(random_); }
  double absolute(double size) { return noise_ > 0 ? size * gauss_(random_) : 0.0; }

  std::mt19937_64 random_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double noise_;
};

}  // namespace anisogran::testing
