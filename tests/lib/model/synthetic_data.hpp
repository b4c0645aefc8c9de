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
  std::vector<double> volume_fractions{0.69, 0.711, 0.75, 0.78, 0.812};
};

class SyntheticData {
 public:
  SyntheticData(unsigned seed, double relative_noise) : random_(seed), noise_(relative_noise) {}

  // Loading to 0.82 then unloading to 0.64 (two branches in one file).
  Series compression(const SyntheticTruth& t) {
    Series s =
        series({column::volume_fraction, column::scaled_pressure, column::coordination_number,
                column::corrected_coordination_number, column::rattler_fraction,
                column::isotropic_fabric, column::deviatoric_fabric});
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
      s.append_row({v, p, c * (1 - r), c, r, f, 0.0});
    }
    return s;
  }

  // Probed states along the shear path at one nu.
  Series moduli(const SyntheticTruth& t, double nu) {
    Series s = series({column::deviatoric_strain, column::volume_fraction, column::isotropic_fabric,
                       column::deviatoric_fabric, column::scaled_pressure,
                       column::scaled_deviatoric_stress, column::bulk_modulus,
                       column::first_anisotropy_modulus, column::second_anisotropy_modulus,
                       column::octahedral_shear_modulus});
    for (double e : {0.0, 0.002, 0.005, 0.01, 0.02, 0.04, 0.07, 0.1, 0.15, 0.2, 0.3}) {
      const double fv = model::isotropic_fabric(t.compression, nu);
      const double p = model::compression_pressure(t.bulk, fv, nu);
      const double fdev = fabric(t, nu, e);
      const double sigma = stress_ratio(t, nu, e) * p;
      const double b =
          model::bulk_modulus(t.bulk, fv, nu, model::isotropic_fabric_log_slope(t.compression, nu));
      s.append_row({e, nu, fv, fdev, p, sigma, b * noisy(),
                    model::anisotropy_modulus(t.a_I, b, fdev) * noisy(),
                    model::anisotropy_modulus(t.a_II, b, fdev) * noisy(),
                    model::octahedral_shear_modulus(t.shear, b, fv, sigma, fdev) * noisy()});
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
    for (const auto& name : names) s.add_column(name, "1");
    return s;
  }
  double noisy() { return 1.0 + noise_ * gauss_(random_); }
  double absolute(double size) { return noise_ > 0 ? size * gauss_(random_) : 0.0; }

  std::mt19937_64 random_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double noise_;
};

}  // namespace anisogran::testing
