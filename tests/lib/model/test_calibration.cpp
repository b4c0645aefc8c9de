// Parameter recovery of every fit of lib/model/calibration from synthetic data
// made with known parameters, and the errors for data that cannot determine them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/types.hpp"
#include "lib/model/synthetic_data.hpp"
#include "model/calibration.hpp"

namespace anisogran::model {
namespace {

using testing::SyntheticData;
using testing::SyntheticTruth;

struct Inputs {
  std::optional<SourcedSeries> compression;
  std::vector<SourcedSeries> moduli, shear;
};

Inputs make_inputs(const SyntheticTruth& truth, unsigned seed, double noise) {
  SyntheticData data(seed, noise);
  Inputs in;
  in.compression = SourcedSeries{"comp.h5", data.compression(truth)};
  for (double nu : truth.volume_fractions) {
    in.moduli.push_back({"moduli_" + std::to_string(nu) + ".h5", data.moduli(truth, nu)});
    in.shear.push_back({"shear_" + std::to_string(nu) + ".h5", data.shear(truth, nu)});
  }
  return in;
}

Calibration run(const Inputs& in) { return calibrate(in.compression, in.moduli, in.shear); }

// (fit, parameter, true value) for every parameter the truth fixes.
std::vector<std::tuple<std::string, std::string, double>> expectations(const SyntheticTruth& t) {
  return {{"isotropic_fabric_scale", "g3", t.compression.g3},
          {"compression_branch", "p0", t.bulk.p0},
          {"compression_branch", "gamma_p", t.bulk.gamma_p},
          {"compression_branch", "nu_c", t.bulk.jamming_volume_fraction},
          {"compression_branch", "C0", t.compression.coordination_at_jamming},
          {"compression_branch", "C1", t.compression.coordination_growth},
          {"compression_branch", "alpha", t.compression.coordination_exponent},
          {"compression_branch", "phi_c", t.compression.rattlers_at_jamming},
          {"compression_branch", "phi_v", t.compression.rattler_decay},
          {column::bulk_modulus, "p0", t.bulk.p0},
          {column::bulk_modulus, "gamma_p", t.bulk.gamma_p},
          {column::bulk_modulus, "nu_c", t.bulk.jamming_volume_fraction},
          {column::first_anisotropy_modulus, "a_I", t.a_I},
          {column::second_anisotropy_modulus, "a_II", t.a_II},
          {column::octahedral_shear_modulus, "ratio_max", t.shear.ratio_max},
          {column::octahedral_shear_modulus, "fabric_min", t.shear.fabric_min},
          {column::octahedral_shear_modulus, "fabric_scale", t.shear.fabric_scale},
          {column::octahedral_shear_modulus, "g_I", t.shear.g_I}};
}

TEST(Calibration, RecoversExactParametersFromNoiseFreeData) {
  const SyntheticTruth truth;
  const Calibration c = run(make_inputs(truth, 1, 0.0));
  for (const auto& [fit, parameter, expected] : expectations(truth)) {
    ASSERT_NE(c.find(fit), nullptr) << fit;
    EXPECT_NEAR(c.find(fit)->result[parameter], expected, 1e-6 * std::abs(expected))
        << fit << "/" << parameter;
  }
  const ShearEvolution at = evolution_at(c.model, 0.711);
  EXPECT_NEAR(at.stress_ratio_max, 0.167, 1e-6);
  EXPECT_NEAR(at.deviatoric_fabric_max, 0.124, 1e-6);
  EXPECT_NEAR(at.fabric_rate, 40.04, 1e-4);
}

// Over 5 seeds and all fits (~200 pulls (fitted - true) / standard error):
// with honest standard errors the pulls are standard normal, so about 0.3% lie
// beyond 3 and none beyond 4, and their RMS is 1.
TEST(Calibration, RecoversParametersWithinThreeStandardErrorsForSeveralSeeds) {
  const SyntheticTruth truth;
  std::vector<double> pulls;
  const auto check = [&](double fitted, double error, double expected, const std::string& what) {
    ASSERT_GT(error, 0.0) << what;
    const double pull = (fitted - expected) / error;
    EXPECT_LT(std::abs(pull), 4.0) << what << " = " << fitted << " ± " << error;
    pulls.push_back(pull);
  };
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Calibration c = run(make_inputs(truth, seed, 0.01));
    for (const auto& [fit, parameter, expected] : expectations(truth)) {
      const FitResult& r = c.find(fit)->result;
      check(r[parameter], r.error(parameter), expected,
            "seed " + std::to_string(seed) + " " + fit + "/" + parameter);
    }
    for (const NamedFit& fit : c.fits) {
      if (!fit.volume_fraction) continue;
      const double nu = *fit.volume_fraction;
      const FitResult& r = fit.result;
      const bool fabric = fit.name == "deviatoric_fabric_evolution";
      const double saturation = fabric ? volume_fraction_decay(truth.fabric_max, nu)
                                       : volume_fraction_decay(truth.stress_ratio_max, nu);
      const double rate =
          fabric ? volume_fraction_decay(truth.fabric_rate, nu) : truth.stress_ratio_rate;
      const std::string what = fit.name + " nu " + std::to_string(nu);
      check(r.value[0], r.standard_error[0], saturation, what + " saturation");
      check(r.value[2], r.standard_error[2], rate, what + " rate");
    }
  }
  double sum2 = 0;
  std::size_t beyond3 = 0;
  for (double pull : pulls) {
    sum2 += pull * pull;
    beyond3 += std::abs(pull) > 3.0;
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(pulls.size()));
  EXPECT_GT(rms, 0.7);
  EXPECT_LT(rms, 1.4);
  EXPECT_LE(static_cast<double>(beyond3), 0.03 * static_cast<double>(pulls.size()));
}

// A Hertz scene's data (P* ~ x^(3/2), Eq. (B) its derivative) with the law's exponent: every
// parameter recovered. Fitted with the linear law's P* ~ x instead, P*'s curvature near jamming
// moves nu_c far below the data (the tiny Hertz workflow: 0.527 for rows at 0.654-0.82), where
// C* = C0 + C1 y^alpha degenerates (alpha -> 0, condition number 2e15).
TEST(Calibration, RecoversTheParametersOfHertzDataWithTheLawsExponent) {
  SyntheticTruth truth;
  truth.bulk.pressure_exponent = 1.5;
  const Inputs in = make_inputs(truth, 1, 0.0);
  CalibrationOptions options;
  options.pressure_exponent = 1.5;
  const Calibration c = calibrate(in.compression, in.moduli, in.shear, options);
  for (const auto& [fit, parameter, expected] : expectations(truth)) {
    ASSERT_NE(c.find(fit), nullptr) << fit;
    EXPECT_NEAR(c.find(fit)->result[parameter], expected, 1e-6 * std::abs(expected))
        << fit << "/" << parameter;
  }
  ASSERT_TRUE(c.model.bulk.has_value());
  EXPECT_EQ(c.model.bulk->pressure_exponent, 1.5);
  EXPECT_NE(c.find("compression_branch")->equation.find("x^1.5"), std::string::npos);
}

TEST(Calibration, UsesTheUnloadingBranch) {
  const SyntheticTruth truth;
  Inputs in = make_inputs(truth, 1, 0.0);
  Series& s = in.compression->series;
  // Spoil the loading branch (rows before the maximum volume fraction).
  auto& pressure = s.columns[1];
  for (std::size_t i = 0; i < 60; ++i) pressure[i] *= 1.3;
  const Calibration c = calibrate(in.compression, {}, {});
  EXPECT_NEAR(c.find("compression_branch")->result["p0"], truth.bulk.p0, 1e-6 * truth.bulk.p0);
  EXPECT_NE(c.find("compression_branch")->data.find("unloading"), std::string::npos);
}

// The end of an unloading run below jamming keeps a marginal P* > 0 on a few rows whose C* and
// phi_r the jamming laws (nu/nu_c - 1)^alpha cannot describe: they leave the compression fits
// (with a note) instead of biasing C0, phi_c and nu_c.
TEST(Calibration, CompressionRowsAtOrBelowJammingLeaveTheFitsWithANote) {
  const SyntheticTruth truth;
  Inputs in = make_inputs(truth, 1, 0.0);
  // volume_fraction, scaled_pressure, coordination_number, corrected_coordination_number,
  // rattler_fraction, isotropic_fabric (Eq. (Fveqn) with the true g3: it holds on every row,
  // being a moment of the size distribution), deviatoric_fabric
  const double g3 = truth.compression.g3;
  in.compression->series.append_row({0.655, 1e-9, 2.0, 4.0, 0.5, g3 * 0.655 * 4.0 * 0.5, 0.0});
  in.compression->series.append_row({0.650, 1e-9, 1.4, 3.5, 0.6, g3 * 0.650 * 3.5 * 0.4, 0.0});
  const Calibration c = calibrate(in.compression, {}, {});
  bool noted = false;
  for (const auto& note : c.notes)
    noted = noted || note.find("2 jammed rows at or below the fitted nu_c") != std::string::npos;
  EXPECT_TRUE(noted);
  const FitResult& branch = c.find("compression_branch")->result;
  for (const auto& [name, expected] :
       {std::pair{"nu_c", truth.bulk.jamming_volume_fraction},
        std::pair{"C0", truth.compression.coordination_at_jamming},
        std::pair{"phi_c", truth.compression.rattlers_at_jamming}, std::pair{"p0", truth.bulk.p0}})
    EXPECT_NEAR(branch[name], expected, 1e-6 * expected) << name;
}

void expect_error(const std::function<void()>& body, const std::vector<std::string>& fragments) {
  try {
    body();
    ADD_FAILURE() << "no Error thrown";
  } catch (const Error& e) {
    for (const auto& fragment : fragments)
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << "'" << fragment << "' not in: " << e.what();
  }
}

TEST(Calibration, AllModuliAtOneVolumeFractionIsAnError) {
  const SyntheticTruth truth;
  Inputs in = make_inputs(truth, 1, 0.0);
  in.moduli.resize(1);
  expect_error([&] { calibrate(in.compression, in.moduli, {}); },
               {"one volume fraction", "Eq. (B)", "moduli_0.69"});
}

TEST(Calibration, ZeroDeviatoricFabricLeavesAnisotropyCoefficientUnidentified) {
  const SyntheticTruth truth;
  Inputs in = make_inputs(truth, 1, 0.0);
  for (auto& table : in.moduli) {
    Series& s = table.series;
    for (std::size_t k = 0; k < s.names.size(); ++k)
      if (s.names[k] == column::deviatoric_fabric ||
          s.names[k] == column::first_anisotropy_modulus ||
          s.names[k] == column::second_anisotropy_modulus)
        std::fill(s.columns[k].begin(), s.columns[k].end(), 0.0);
  }
  expect_error([&] { calibrate(in.compression, in.moduli, {}); },
               {"a_I", "every abscissa is zero"});
}

TEST(Calibration, TooFewPointsIsAnError) {
  const SyntheticTruth truth;
  Inputs in = make_inputs(truth, 1, 0.0);
  Series& s = in.shear[0].series;
  for (auto& column : s.columns) column.resize(3);  // 3 points, 3 parameters
  expect_error([&] { calibrate({}, {}, {in.shear[0]}); }, {"3 data points", "3 parameters"});
}

TEST(Calibration, ShearSeriesAtOneVolumeFractionCannotFitTheNuRelations) {
  const SyntheticTruth truth;
  SyntheticData data(1, 0.0);
  std::vector<SourcedSeries> shear;
  for (int i = 0; i < 3; ++i) shear.push_back({"s.h5", data.shear(truth, 0.711)});
  const Inputs in = make_inputs(truth, 1, 0.0);
  expect_error([&] { calibrate(in.compression, {}, shear); }, {"one volume fraction"});
}

TEST(Calibration, TwoShearSeriesGivePerSeriesValuesOnly) {
  const SyntheticTruth truth;
  const Inputs in = make_inputs(truth, 1, 0.0);
  const Calibration c = calibrate(in.compression, {}, {in.shear[0], in.shear[1]});
  EXPECT_FALSE(c.model.fabric_max_vs_nu.has_value());
  EXPECT_NEAR(evolution_at(c.model, 0.711).deviatoric_fabric_max, 0.124, 1e-6);
  expect_error([&] { evolution_at(c.model, 0.75); }, {"0.75", "0.69", "0.711"});
}

TEST(Calibration, ColumnErrorsNameFileColumnAndExpectation) {
  const SyntheticTruth truth;
  Inputs in = make_inputs(truth, 1, 0.0);
  Inputs missing = in;
  Series& m = missing.moduli[0].series;
  m.names[6] = "bulk";  // bulk_modulus renamed
  expect_error([&] { calibrate(missing.compression, missing.moduli, {}); },
               {"moduli_0.69", "missing column '" + std::string(column::bulk_modulus) + "'"});
  Inputs units = in;
  units.moduli[2].series.units[6] = "Pa";
  expect_error(
      [&] { calibrate(units.compression, units.moduli, {}); },
      {"moduli_0.75", "'" + std::string(column::bulk_modulus) + "'", "unit 'Pa'", "expected '1'"});
  Inputs reversed = in;
  auto& strain = reversed.shear[1].series.columns[0];
  std::swap(strain[10], strain[11]);
  expect_error([&] { calibrate({}, {}, reversed.shear); },
               {"shear_0.711", column::deviatoric_strain, "row 11"});
}

}  // namespace
}  // namespace anisogran::model

namespace anisogran::model {
namespace {

// Real small packings give initial states whose (G/B)_ini shows no saturation with F_v: a
// constant ratio leaves F_v^min and F_v^alpha of Eq. (iso_GB) undetermined. The calibration
// then holds them and fits (G/B)_max and g_I only, with a note, instead of failing.
TEST(Calibration, ConstantInitialShearRatioFallsBackToTheReducedEquationG) {
  const SyntheticTruth truth;
  Inputs in = make_inputs(truth, 1, 0.0);
  const double ratio = 0.4;
  for (auto& table : in.moduli) {
    Series& s = table.series;
    const auto& bulk = s.column(column::bulk_modulus);
    for (std::size_t k = 0; k < s.names.size(); ++k)
      if (s.names[k] == column::octahedral_shear_modulus)
        for (std::size_t row = 0; row < bulk.size(); ++row) s.columns[k][row] = ratio * bulk[row];
  }
  const Calibration calibration = run(in);
  const NamedFit* shear = nullptr;
  for (const auto& fit : calibration.fits)
    if (fit.name == column::octahedral_shear_modulus) shear = &fit;
  ASSERT_NE(shear, nullptr);
  EXPECT_EQ(shear->result.names, (std::vector<std::string>{"ratio_max", "g_I"}));
  EXPECT_NEAR(shear->result["ratio_max"], ratio, 1e-6);
  EXPECT_NEAR(shear->result["g_I"], 0.0, 1e-6);
  bool noted = false;
  for (const auto& note : calibration.notes)
    noted = noted || note.find("reduced Eq. (G) fit") != std::string::npos;
  EXPECT_TRUE(noted);
  ASSERT_TRUE(calibration.model.shear_modulus.has_value());
  EXPECT_NEAR(calibration.model.shear_modulus->ratio_max, ratio, 1e-6);
}

}  // namespace
}  // namespace anisogran::model
