// Weighted nonlinear least squares (Levenberg-Marquardt) and the linear
// one-parameter fit y = c x, both reporting through one FitResult so that every
// fitted parameter of the paper (Table moduli_param and section 5) carries the
// same evidence: value, standard error, number of points, degrees of freedom,
// reduced chi^2, R^2 and the condition number of the normal equations.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace anisogran::model {

enum class FitFlag {
  ok,               // converged, well-conditioned
  not_converged,    // iteration limit reached; the values are the best found
  ill_conditioned,  // scaled condition number above FitOptions::flag_condition
};
std::string to_string(FitFlag flag);

struct FitResult {
  std::vector<std::string> names;
  Eigen::VectorXd value;
  Eigen::VectorXd standard_error;  // sqrt(diag(s^2 (J^T W J)^-1)), s^2 = reduced chi^2
  Eigen::MatrixXd covariance;
  std::size_t n_points = 0;
  std::size_t dof = 0;  // n_points - number of parameters
  double chi2 = 0;      // sum w r^2
  double reduced_chi2 = 0;
  double r_squared = 0;  // 1 - chi2 / sum w (y - weighted mean)^2
  // Of J^T W J after scaling each column of J to unit norm, so that it measures
  // how well the data separate the parameters, whatever their units.
  double condition_number = 0;
  int iterations = 0;
  FitFlag flag = FitFlag::ok;

  double operator[](const std::string& name) const;  // value by name; Error if unknown
  double error(const std::string& name) const;       // standard error by name
};

struct FitOptions {
  int max_iterations = 500;
  double relative_tolerance = 1e-12;  // on chi^2 and on the step
  double flag_condition = 1e10;       // above: FitFlag::ill_conditioned
  double singular_condition = 1e14;   // above: Error, a parameter is not identified
};

// The model returns its prediction at every data point for a parameter vector;
// a non-finite prediction rejects the trial step (so models may refuse values
// outside their domain, e.g. nu <= nu_c under a fractional power).
struct FitProblem {
  std::string what;  // names the data in error messages ("bulk modulus vs F_v")
  std::vector<std::string> names;
  Eigen::VectorXd initial;
  Eigen::VectorXd y;
  Eigen::VectorXd weights;  // 1/sigma_i^2; empty: all 1
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> model;
};

// Throws Error if n <= p, if the initial prediction is not finite, or if J^T W J
// is singular (a parameter the data do not determine).
FitResult fit_nonlinear(const FitProblem& problem, const FitOptions& options = {});

// y = c x through the origin (the paper's Eq. (A_1), (A_2), (G) coefficients).
// Throws Error if n <= 1 or if every x is zero (c unidentifiable).
FitResult fit_proportional(const std::string& what, const std::string& name,
                           const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& weights = {});

// Unweighted linear least squares y ~ X b, used for initial guesses of models
// that are linear in some parameters; returns b and the residual sum of squares.
struct LinearSolution {
  Eigen::VectorXd coefficients;
  double rss = 0;
};
LinearSolution solve_linear(const Eigen::MatrixXd& design, const Eigen::VectorXd& y);

}  // namespace anisogran::model
