// The parts of calibrate() (model/calibration.hpp) in files of their own, and the pieces they
// share with calibration.cpp, which fits the compression branch: lib/model's, not the tools'.
//   moduli_fit.cpp           Eqs. (B), (A_1), (A_2), (iso_GB), (G) from the moduli tables
//   shear_evolution_fit.cpp  s_dev^max, F_dev^max, beta_F and their nu-dependence from the shear
//                            series
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model/calibration.hpp"

namespace anisogran::model {

// The moduli relations: a_I, a_II, and B and Goct where the data determine them (calibration's
// notes say which were not fitted and why).
void fit_moduli(const std::vector<SourcedSeries>& tables,
                const std::optional<CompressionRelations>& compression,
                const CalibrationOptions& options, Calibration& calibration);

// The shear evolution: one ShearEvolution per volume fraction, and the nu-relations from
// CalibrationOptions::min_series_for_volume_fraction_fit of them when nu_c is known.
void fit_shear(const std::vector<SourcedSeries>& series, const CalibrationOptions& options,
               Calibration& calibration);

// The values as an Eigen vector (a copy).
Eigen::VectorXd as_vector(const std::vector<double>& values);
// The values whose `keep` is true.
Eigen::VectorXd rows_where(const Eigen::VectorXd& values, const std::vector<bool>& keep);
// Error naming `what` when every nu is the same (within 1e-6).
void require_several_volume_fractions(const Eigen::VectorXd& nu, const std::string& what);

// Initial guess for a model that is linear in some parameters once the others
// are fixed: the grid candidate whose linear sub-problem has the least residual.
template <typename Candidates, typename Evaluate>
auto best_candidate(const Candidates& candidates, Evaluate evaluate) {
  double best_rss = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best;
  for (const auto& candidate : candidates) {
    auto [parameters, rss] = evaluate(candidate);
    if (std::isfinite(rss) && parameters.allFinite() && rss < best_rss) {
      best_rss = rss;
      best = parameters;
    }
  }
  return best;
}

// n points from low to high, evenly spaced (linear_grid) or evenly spaced in ln (log_grid).
std::vector<double> linear_grid(double low, double high, int n);
std::vector<double> log_grid(double low, double high, int n);

}  // namespace anisogran::model
