// Hard cases of the incremental model (lib/model/incremental) and of the fits on degenerate data
// (lib/model/least_squares, calibration), plus the predict examples a new user once ran
// would run them. docs/hard_cases.md lists each case and what it found.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/series.hpp"
#include "core/types.hpp"
#include "model/calibration.hpp"
#include "model/incremental.hpp"
#include "model/least_squares.hpp"
#include "tools/model_tool_inputs.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;
using model::IncrementalModel;
using model::ModelState;
using model::PathSegment;

model::IncrementalParameters truth_parameters() {
  const SyntheticTruth t;
  return {t.compression, t.bulk, t.a_I, t.a_II, t.shear, {0.711, 0.167, 0.124, 40.04}};
}

ModelState isotropic_state(double nu = 0.711) {
  const SyntheticTruth t;
  const double fabric = model::isotropic_fabric(t.compression, nu);
  return {model::compression_pressure(t.bulk, fabric, nu), 0.0, 0.0, fabric, nu};
}

void expect_finite(const std::vector<model::PathPoint>& points) {
  for (const auto& p : points) {
    const ModelState& s = p.state;
    ASSERT_TRUE(std::isfinite(s.scaled_pressure) && std::isfinite(s.scaled_deviatoric_stress) &&
                std::isfinite(s.deviatoric_fabric) && std::isfinite(s.isotropic_fabric) &&
                std::isfinite(p.moduli.bulk) && std::isfinite(p.moduli.octahedral_shear));
    ASSERT_GT(s.scaled_pressure, 0.0);
  }
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// --- the model -----------------------------------------------------------------------------

// At steady state in the direction of loading, S = S_F = 0: the model holds the state (floor on
// S^I, no 0/0) however long the path. The fixed point is stiff (rate ~ 1/floor), so explicit
// Heun keeps it to its error bound, not to the last bit: the deviation stays within 10x the
// tolerance over a strain of 2 and shrinks with it (the safer, tighter run).
TEST(HardModel, SteadyStateIsHeldToTheTolerance) {
  ModelState s = isotropic_state();
  s.scaled_deviatoric_stress = 0.167 * s.scaled_pressure;
  s.deviatoric_fabric = 0.124;
  double previous = 1.0;
  for (double tolerance : {1e-7, 1e-10}) {
    model::IntegrationOptions options;
    options.tolerance = tolerance;
    IncrementalModel m(truth_parameters(), options);
    const auto points = model::integrate_path(m, s, {{PathSegment::Kind::deviatoric, 2.0}});
    ASSERT_NO_FATAL_FAILURE(expect_finite(points));
    EXPECT_EQ(points.size(), 2001u);
    double deviation = 0;
    for (const auto& p : points) {
      deviation = std::max(deviation, std::abs(p.state.scaled_pressure / s.scaled_pressure - 1));
      deviation = std::max(
          deviation, std::abs(p.state.scaled_deviatoric_stress / s.scaled_deviatoric_stress - 1));
      EXPECT_DOUBLE_EQ(p.state.deviatoric_fabric, s.deviatoric_fabric);
    }
    EXPECT_LT(deviation, 10 * tolerance);
    EXPECT_LT(deviation, previous);
    previous = deviation;
  }
}

// Reversal from steady state (S = 0 before, S^I = 2 after): the first response is elastic,
// d sigma*_dev / d eps_dev = -Goct and dP*/d eps_dev = -A_1 at the reversal point.
TEST(HardModel, ReversalAtZeroIsotropyIsElastic) {
  ModelState s = isotropic_state();
  s.scaled_deviatoric_stress = 0.167 * s.scaled_pressure;
  s.deviatoric_fabric = 0.124;
  model::IntegrationOptions options;
  options.steps_per_unit_strain = 1e6;
  IncrementalModel m(truth_parameters(), options);
  const auto points = model::integrate_path(
      m, s, {{PathSegment::Kind::deviatoric, 0.1}, {PathSegment::Kind::deviatoric, -1e-5}});
  ASSERT_NO_FATAL_FAILURE(expect_finite(points));
  const auto& turn = points[100000];
  const auto& next = points[100001];
  const double h = 1e-6;
  EXPECT_NEAR((next.state.scaled_deviatoric_stress - turn.state.scaled_deviatoric_stress) / -h,
              turn.moduli.octahedral_shear, 1e-3 * turn.moduli.octahedral_shear);
  EXPECT_NEAR((next.state.scaled_pressure - turn.state.scaled_pressure) / -h,
              turn.moduli.first_anisotropy, 1e-3 * turn.moduli.first_anisotropy);
}

// F_dev starting at F_dev^max under further loading: S_F = 0, so F_dev stays at its maximum
// exactly and never overshoots, while the stress still evolves.
TEST(HardModel, FabricAtItsMaximumStaysThere) {
  ModelState s = isotropic_state();
  s.deviatoric_fabric = 0.124;
  IncrementalModel m(truth_parameters(), {});
  const auto points = model::integrate_path(m, s, {{PathSegment::Kind::deviatoric, 0.5}});
  ASSERT_NO_FATAL_FAILURE(expect_finite(points));
  for (const auto& p : points) EXPECT_DOUBLE_EQ(p.state.deviatoric_fabric, 0.124);
  EXPECT_NEAR(points.back().state.scaled_deviatoric_stress / points.back().state.scaled_pressure,
              0.167, 1e-3);
}

// Compressing beyond the fitted range (nu 0.711 -> 0.711 e^0.3 = 0.96): a defined, finite,
// monotonic answer; decompressing below nu_c is a clear error naming the --path segment.
TEST(HardModel, PathLeavingTheFittedRange) {
  IncrementalModel up(truth_parameters(), {});
  const auto points =
      model::integrate_path(up, isotropic_state(), {{PathSegment::Kind::volumetric, 0.3}});
  ASSERT_NO_FATAL_FAILURE(expect_finite(points));
  for (std::size_t k = 1; k < points.size(); ++k)
    ASSERT_GT(points[k].state.scaled_pressure, points[k - 1].state.scaled_pressure);
  EXPECT_NEAR(points.back().state.volume_fraction, 0.711 * std::exp(0.3), 1e-12);

  IncrementalModel down(truth_parameters(), {});
  const std::string message = error_of([&] {
    model::integrate_path(down, isotropic_state(), {{PathSegment::Kind::volumetric, -0.5}});
  });
  EXPECT_NE(message.find("--path segment 1 'vol:-0.5'"), std::string::npos) << message;
  EXPECT_NE(message.find("unjams"), std::string::npos) << message;
}

// Below nu_c the relations have no value (C* of a negative distance): an error naming
// --volume-fraction and the fitted nu_c, before any step.
TEST(HardModel, InitialStateBelowJammingIsAnError) {
  for (double nu : {0.5, 0.6, 0.65, 0.658}) {
    IncrementalModel m(truth_parameters(), {});
    ModelState s = isotropic_state();
    s.volume_fraction = nu;
    const std::string message = error_of([&] {
      model::integrate_path(m, s, {{PathSegment::Kind::deviatoric, 0.1}});
    });
    EXPECT_NE(message.find("--volume-fraction"), std::string::npos) << message;
    EXPECT_NE(message.find("nu_c = 0.658"), std::string::npos) << message;
  }
}

// Extreme amounts: 1e308 is refused by the output-point bound before any work; 1e-300 is a
// defined answer (one output step, state unchanged to round-off); a step bound stops any path.
TEST(HardModel, ExtremePathAmounts) {
  IncrementalModel huge(truth_parameters(), {});
  const std::string message = error_of([&] {
    model::integrate_path(huge, isotropic_state(), {{PathSegment::Kind::deviatoric, 1e308}});
  });
  EXPECT_NE(message.find("--path segment 1 'dev:+1e+308'"), std::string::npos) << message;
  EXPECT_NE(message.find("--steps-per-unit-strain"), std::string::npos) << message;

  IncrementalModel tiny(truth_parameters(), {});
  const auto points =
      model::integrate_path(tiny, isotropic_state(), {{PathSegment::Kind::volumetric, 1e-300}});
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1].state.scaled_pressure, points[0].state.scaled_pressure);

  model::IntegrationOptions bounded;
  bounded.max_steps = 50;
  IncrementalModel limited(truth_parameters(), bounded);
  const std::string limit = error_of([&] {
    model::integrate_path(limited, isotropic_state(), {{PathSegment::Kind::deviatoric, 0.4}});
  });
  EXPECT_NE(limit.find("more than 50 integration steps"), std::string::npos) << limit;
}

// --- predict as a user runs it (each with a time limit) ---------------------------------------

class HardPredict : public ::testing::Test {
 protected:
  void SetUp() override {
    const ModelToolInputs inputs(dir);
    const ToolResult r = run_tool("fit", inputs.fit_arguments(params));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  ToolResult predict(double nu, const std::string& path) const {
    const ModelState s = isotropic_state(std::max(nu, 0.711));
    return run_tool_limited("predict",
                            {"--params", params, "--path", path, "--initial-pressure",
                             std::to_string(s.scaled_pressure), "--initial-deviatoric-stress", "0",
                             "--initial-deviatoric-fabric", "0", "--isotropic-fabric",
                             std::to_string(s.isotropic_fabric), "--volume-fraction",
                             std::to_string(nu), "--out", dir.file("out.h5"), "--quiet"},
                            20);
  }
  ScratchDir dir;
  std::string params = dir.file("params.yaml");
};

// predict once spun at 100 % CPU for nu below nu_c. Now: exit 1 within the time limit,
// one line naming --volume-fraction, nothing written.
TEST_F(HardPredict, BelowJammingEndsWithOneLineNamingTheOption) {
  for (double nu : {0.5, 0.6, 0.65}) {
    const auto start = std::chrono::steady_clock::now();
    const ToolResult r = predict(nu, "dev:+0.4,dev:-0.8,dev:+0.4");
    EXPECT_EQ(r.exit_code, 1) << nu << ": " << r.err;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    EXPECT_NE(r.err.find("--volume-fraction"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("out.h5")));
  }
}

// dev:+1e308 and vol:-0.5 failed with "the step cannot be made small enough" naming
// no option. Now each names --path and its segment.
TEST_F(HardPredict, ExtremePathsNameTheOption) {
  for (const char* path : {"dev:+1e308", "vol:-0.5", "dev:+0.1,vol:-0.5"}) {
    const ToolResult r = predict(0.711, path);
    EXPECT_EQ(r.exit_code, 1) << path << ": " << r.err;
    EXPECT_NE(r.err.find("--path segment"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("out.h5")));
  }
}

// --- fits on degenerate data ---------------------------------------------------------------

// All probed states at one nu: the nu-dependent fits are refused with a message, not a NaN.
TEST(HardFit, OneVolumeFractionIsRefused) {
  const SyntheticTruth t;
  SyntheticData data(3, 0.005);
  const model::SourcedSeries moduli{"m.h5", data.moduli(t, 0.711)};
  const std::string message = error_of([&] { model::calibrate(std::nullopt, {moduli}, {}); });
  EXPECT_NE(message.find("one volume fraction"), std::string::npos) << message;
}

// Exactly collinear data y = c x: the closed form c, zero scatter, finite standard error 0.
TEST(HardFit, CollinearPointsGiveTheClosedForm) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(7, 0.01, 0.07);
  const Eigen::VectorXd y = 1.37 * x;
  const model::FitResult r = model::fit_proportional("line", "a_I", x, y);
  EXPECT_NEAR(r["a_I"], 1.37, 1e-14);
  EXPECT_TRUE(std::isfinite(r.error("a_I")));
  EXPECT_LT(r.error("a_I"), 1e-13);
  EXPECT_NEAR(r.r_squared, 1.0, 1e-12);
}

// A compression series that continues below jamming (P* = 0, C* = 0, phi_r = 1): those rows are
// left out, the fit equals the one without them.
TEST(HardFit, RowsBelowJammingAreLeftOut) {
  const SyntheticTruth t;
  SyntheticData clean_data(5, 0.005), padded_data(5, 0.005);
  const Series clean = clean_data.compression(t);
  Series padded = padded_data.compression(t);
  for (double nu : {0.65, 0.62, 0.60, 0.55}) {
    std::vector<double> row(padded.names.size(), 0.0);
    row[0] = nu;
    row[4] = 1.0;  // rattler_fraction: every particle a rattler
    padded.append_row(row);
  }
  const auto a = model::calibrate(model::SourcedSeries{"c.h5", clean}, {}, {});
  const auto b = model::calibrate(model::SourcedSeries{"c.h5", padded}, {}, {});
  ASSERT_TRUE(a.model.compression && b.model.compression);
  EXPECT_DOUBLE_EQ(a.model.compression->jamming_volume_fraction,
                   b.model.compression->jamming_volume_fraction);
  EXPECT_DOUBLE_EQ(a.model.compression->coordination_growth,
                   b.model.compression->coordination_growth);
  EXPECT_TRUE(std::isfinite(b.model.compression->coordination_exponent));
}

// Two parameters that enter only as a product: J^T J is singular; an Error naming the data,
// never a NaN standard error.
TEST(HardFit, SingularJacobianIsAnError) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
  const model::FitProblem problem{
      "product",
      {"a", "b"},
      Eigen::Vector2d(1.0, 2.0),
      Eigen::VectorXd(3.0 * x),
      {},
      [x](const Eigen::VectorXd& p) { return Eigen::VectorXd(p[0] * p[1] * x); }};
  const std::string message = error_of([&] { model::fit_nonlinear(problem); });
  EXPECT_NE(message.find("product"), std::string::npos) << message;
}

}  // namespace
}  // namespace anisogran::testing
