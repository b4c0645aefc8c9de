#include "model/least_squares.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/types.hpp"

namespace anisogran::model {

std::string to_string(FitFlag flag) {
  switch (flag) {
    case FitFlag::ok:
      return "ok";
    case FitFlag::not_converged:
      return "not_converged";
    case FitFlag::ill_conditioned:
      return "ill_conditioned";
  }
  return "unknown";
}

namespace {

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error("fit has no parameter '" + name + "' (it has: " + known + ")");
}

Eigen::VectorXd weights_or_ones(const Eigen::VectorXd& weights, Eigen::Index n,
                                const std::string& what) {
  if (weights.size() == 0) return Eigen::VectorXd::Ones(n);
  if (weights.size() != n)
    throw Error(what + ": " + std::to_string(weights.size()) + " weights for " + std::to_string(n) +
                " points");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(weights[i]) || weights[i] <= 0)
      throw Error(what + ": weight " + std::to_string(weights[i]) + " of point " +
                  std::to_string(i) + " is not a positive finite number");
  return weights;
}

void require_finite_data(const Eigen::VectorXd& values, const std::string& what) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw Error(what + ": data point " + std::to_string(i) + " is not finite (" +
                  std::to_string(values[i]) + ")");
}

void require_enough_points(std::size_t n, std::size_t p, const std::string& what) {
  if (n <= p)
    throw Error(what + ": " + std::to_string(n) + " data points cannot determine " +
                std::to_string(p) + " parameters (need more points than parameters)");
}

double weighted_chi2(const Eigen::VectorXd& residual, const Eigen::VectorXd& w) {
  return (w.array() * residual.array().square()).sum();
}

bool all_finite(const Eigen::VectorXd& v) { return v.allFinite(); }

// Central differences; one-sided where the model refuses one side (a domain edge).
Eigen::MatrixXd numerical_jacobian(const FitProblem& problem, const Eigen::VectorXd& p,
                                   const Eigen::VectorXd& at_p) {
  const Eigen::Index n = at_p.size();
  Eigen::MatrixXd jacobian(n, p.size());
  for (Eigen::Index j = 0; j < p.size(); ++j) {
    const double h = 1e-6 * std::max(std::abs(p[j]), 1e-4);
    Eigen::VectorXd plus = p, minus = p;
    plus[j] += h;
    minus[j] -= h;
    const Eigen::VectorXd f_plus = problem.model(plus);
    const Eigen::VectorXd f_minus = problem.model(minus);
    if (all_finite(f_plus) && all_finite(f_minus))
      jacobian.col(j) = (f_plus - f_minus) / (2 * h);
    else if (all_finite(f_plus))
      jacobian.col(j) = (f_plus - at_p) / h;
    else if (all_finite(f_minus))
      jacobian.col(j) = (at_p - f_minus) / h;
    else
      throw Error(problem.what + ": the model is not finite around " + problem.names[j] + " = " +
                  std::to_string(p[j]));
  }
  return jacobian;
}

// Statistics shared by the nonlinear and the linear fits.
void fill_statistics(FitResult& result, const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& y,
                     const Eigen::VectorXd& residual, const Eigen::VectorXd& w,
                     const std::string& what, const FitOptions& options) {
  const Eigen::Index p = jacobian.cols();
  result.n_points = static_cast<std::size_t>(y.size());
  result.dof = result.n_points - static_cast<std::size_t>(p);
  result.chi2 = weighted_chi2(residual, w);
  result.reduced_chi2 = result.chi2 / static_cast<double>(result.dof);
  const double mean = (w.array() * y.array()).sum() / w.sum();
  const double total = (w.array() * (y.array() - mean).square()).sum();
  result.r_squared = total > 0 ? 1.0 - result.chi2 / total : (result.chi2 == 0 ? 1.0 : 0.0);

  const Eigen::MatrixXd normal = jacobian.transpose() * w.asDiagonal() * jacobian;
  Eigen::VectorXd scale(p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const double norm = std::sqrt(normal(j, j));
    if (!(norm > 0))
      throw Error(what + ": the data carry no information on parameter '" +
                  result.names[static_cast<std::size_t>(j)] +
                  "' (its column of the Jacobian is zero); it cannot be fitted");
    scale[j] = 1.0 / norm;
  }
  const Eigen::MatrixXd scaled = scale.asDiagonal() * normal * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
  const double smallest = eigen.eigenvalues().minCoeff();
  const double largest = eigen.eigenvalues().maxCoeff();
  result.condition_number =
      smallest > 0 ? largest / smallest : std::numeric_limits<double>::infinity();
  if (!(result.condition_number < options.singular_condition)) {
    std::ostringstream message;
    message << what << ": the data do not separate the parameters (";
    for (std::size_t i = 0; i < result.names.size(); ++i)
      message << (i ? ", " : "") << result.names[i];
    message << "): condition number " << result.condition_number << " of J^T J exceeds "
            << options.singular_condition << "; add data that vary the relevant variable";
    throw Error(message.str());
  }
  if (result.condition_number > options.flag_condition && result.flag == FitFlag::ok)
    result.flag = FitFlag::ill_conditioned;
  const Eigen::MatrixXd inverse_scaled = scaled.inverse();
  result.covariance =
      result.reduced_chi2 * (scale.asDiagonal() * inverse_scaled * scale.asDiagonal());
  result.standard_error = result.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace

double FitResult::operator[](const std::string& name) const {
  return value[static_cast<Eigen::Index>(index_of(names, name))];
}

double FitResult::error(const std::string& name) const {
  return standard_error[static_cast<Eigen::Index>(index_of(names, name))];
}

FitResult fit_nonlinear(const FitProblem& problem, const FitOptions& options) {
  const auto n = static_cast<std::size_t>(problem.y.size());
  const auto p = static_cast<std::size_t>(problem.initial.size());
  if (problem.names.size() != p)
    throw Error(problem.what + ": " + std::to_string(problem.names.size()) + " names for " +
                std::to_string(p) + " parameters");
  require_enough_points(n, p, problem.what);
  require_finite_data(problem.y, problem.what);
  const Eigen::VectorXd w = weights_or_ones(problem.weights, problem.y.size(), problem.what);

  FitResult result;
  result.names = problem.names;
  Eigen::VectorXd parameters = problem.initial;
  Eigen::VectorXd prediction = problem.model(parameters);
  if (prediction.size() != problem.y.size() || !all_finite(prediction))
    throw Error(problem.what + ": the model is not finite at the initial guess");
  Eigen::VectorXd residual = problem.y - prediction;
  double chi2 = weighted_chi2(residual, w);

  // Levenberg-Marquardt with Marquardt's diagonal scaling: the damping adapts
  // between gradient descent (far from the minimum) and Gauss-Newton (near it).
  double damping = 1e-3;
  bool converged = false;
  for (result.iterations = 0; result.iterations < options.max_iterations && !converged;
       ++result.iterations) {
    if (chi2 == 0) {
      converged = true;
      break;
    }
    const Eigen::MatrixXd jacobian = numerical_jacobian(problem, parameters, prediction);
    const Eigen::MatrixXd normal = jacobian.transpose() * w.asDiagonal() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * (w.asDiagonal() * residual);
    bool accepted = false;
    while (!accepted) {
      Eigen::MatrixXd damped = normal;
      for (Eigen::Index j = 0; j < damped.rows(); ++j)
        damped(j, j) += damping * std::max(normal(j, j), 1e-300);
      const Eigen::VectorXd step = damped.ldlt().solve(gradient);
      const Eigen::VectorXd trial = parameters + step;
      const Eigen::VectorXd trial_prediction = problem.model(trial);
      const double trial_chi2 = all_finite(trial_prediction) && all_finite(step)
                                    ? weighted_chi2(problem.y - trial_prediction, w)
                                    : std::numeric_limits<double>::infinity();
      if (trial_chi2 <= chi2) {
        const double decrease = chi2 - trial_chi2;
        const bool small_step =
            step.norm() <= options.relative_tolerance * (parameters.norm() + 1e-300);
        parameters = trial;
        prediction = trial_prediction;
        residual = problem.y - prediction;
        chi2 = trial_chi2;
        damping = std::max(damping / 10, 1e-12);
        accepted = true;
        converged = decrease <= options.relative_tolerance * chi2 || small_step;
      } else {
        damping *= 10;
        // No step, however short, lowers chi^2: the minimum is reached to
        // machine precision.
        if (damping > 1e16) {
          accepted = true;
          converged = true;
        }
      }
    }
  }
  result.flag = converged ? FitFlag::ok : FitFlag::not_converged;
  result.value = parameters;
  fill_statistics(result, numerical_jacobian(problem, parameters, prediction), problem.y, residual,
                  w, problem.what, options);
  return result;
}

FitResult fit_proportional(const std::string& what, const std::string& name,
                           const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& weights) {
  if (x.size() != y.size())
    throw Error(what + ": " + std::to_string(x.size()) + " abscissae for " +
                std::to_string(y.size()) + " values");
  require_enough_points(static_cast<std::size_t>(y.size()), 1, what);
  require_finite_data(x, what);
  require_finite_data(y, what);
  const Eigen::VectorXd w = weights_or_ones(weights, y.size(), what);
  const double sxx = (w.array() * x.array().square()).sum();
  if (!(sxx > 0))
    throw Error(what + ": every abscissa is zero, so '" + name +
                "' is not determined (e.g. F_dev = 0 in every state: probe anisotropic states)");
  FitResult result;
  result.names = {name};
  result.value = Eigen::VectorXd::Constant(1, (w.array() * x.array() * y.array()).sum() / sxx);
  result.iterations = 0;
  fill_statistics(result, x, y, y - result.value[0] * x, w, what, FitOptions{});
  return result;
}

LinearSolution solve_linear(const Eigen::MatrixXd& design, const Eigen::VectorXd& y) {
  LinearSolution solution;
  solution.coefficients = design.colPivHouseholderQr().solve(y);
  solution.rss = (y - design * solution.coefficients).squaredNorm();
  if (!std::isfinite(solution.rss)) solution.rss = std::numeric_limits<double>::infinity();
  return solution;
}

}  // namespace anisogran::model
