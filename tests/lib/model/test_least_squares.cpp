// The generic fits against closed-form cases: exact recovery, standard errors
// equal to the scatter they describe, and errors for undetermined parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/types.hpp"
#include "model/least_squares.hpp"

namespace anisogran::model {
namespace {

FitProblem exponential_problem(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  return {
      "exponential",
      {"amplitude", "rate"},
      Eigen::Vector2d(1.0, 1.0),
      y,
      {},
      [x](const Eigen::VectorXd& p) { return Eigen::VectorXd(p[0] * (-p[1] * x.array()).exp()); }};
}

TEST(LeastSquares, RecoversExponentialExactly) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(20, 0.0, 2.0);
  const Eigen::VectorXd y = 3.0 * (-1.7 * x.array()).exp();
  const FitResult r = fit_nonlinear(exponential_problem(x, y));
  EXPECT_NEAR(r["amplitude"], 3.0, 1e-9);
  EXPECT_NEAR(r["rate"], 1.7, 1e-9);
  EXPECT_EQ(r.n_points, 20u);
  EXPECT_EQ(r.dof, 18u);
  EXPECT_EQ(r.flag, FitFlag::ok);
  EXPECT_NEAR(r.r_squared, 1.0, 1e-12);
}

TEST(LeastSquares, StandardErrorMatchesScatterOverSeeds) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(40, 0.0, 2.0);
  double sum2 = 0;
  const int seeds = 200;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 random(static_cast<unsigned>(seed));
    std::normal_distribution<double> gauss(0.0, 0.05);
    Eigen::VectorXd y = 3.0 * (-1.7 * x.array()).exp();
    for (auto& v : y) v += gauss(random);
    const FitResult r = fit_nonlinear(exponential_problem(x, y));
    const double pull = (r["rate"] - 1.7) / r.error("rate");
    sum2 += pull * pull;
    EXPECT_NEAR(std::sqrt(r.reduced_chi2), 0.05, 0.02);
  }
  EXPECT_NEAR(std::sqrt(sum2 / seeds), 1.0, 0.15);
}

TEST(LeastSquares, ProportionalFitIsTheClosedForm) {
  const Eigen::Vector4d x(1, 2, 3, 4), y(2.1, 3.9, 6.2, 7.8);
  const FitResult r = fit_proportional("line", "c", x, y);
  const double c = x.dot(y) / x.dot(x);
  EXPECT_DOUBLE_EQ(r["c"], c);
  const double s2 = (y - c * x).squaredNorm() / 3.0;
  EXPECT_NEAR(r.error("c"), std::sqrt(s2 / x.dot(x)), 1e-12);
  EXPECT_EQ(r.dof, 3u);
}

TEST(LeastSquares, TooFewPointsIsAnError) {
  const Eigen::Vector2d x(0, 1), y(1, 2);
  EXPECT_THROW(fit_nonlinear(exponential_problem(x, y)), Error);
  EXPECT_THROW(fit_proportional("line", "c", Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1)),
               Error);
}

TEST(LeastSquares, UnidentifiedParameterIsAnError) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
  // y = a + b * 0: b has no influence.
  FitProblem problem{"flat",
                     {"a", "b"},
                     Eigen::Vector2d(0.5, 0.5),
                     x,
                     {},
                     [n = x.size()](const Eigen::VectorXd& p) {
                       return Eigen::VectorXd(Eigen::VectorXd::Constant(n, p[0] + 0.0 * p[1]));
                     }};
  try {
    fit_nonlinear(problem);
    ADD_FAILURE() << "no Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'b'"), std::string::npos) << e.what();
  }
  // Two parameters that only enter as a sum are not separated.
  problem.model = [n = x.size()](const Eigen::VectorXd& p) {
    return Eigen::VectorXd(Eigen::VectorXd::Constant(n, p[0] + p[1]));
  };
  EXPECT_THROW(fit_nonlinear(problem), Error);
  EXPECT_THROW(fit_proportional("zero", "a_I", Eigen::VectorXd::Zero(5), Eigen::VectorXd::Ones(5)),
               Error);
}

}  // namespace
}  // namespace anisogran::model
