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
  // being a moment of the size distribution), deviatoric_fabric, kinetic and elastic energy (in
  // equilibrium)
  const double g3 = truth.compression.g3;
  in.compression->series.append_row(
      {0.655, 1e-9, 2.0, 4.0, 0.5, g3 * 0.655 * 4.0 * 0.5, 0.0, 0.0, 1.0});
  in.compression->series.append_row(
      {0.650, 1e-9, 1.4, 3.5, 0.6, g3 * 0.650 * 3.5 * 0.4, 0.0, 0.0, 1.0});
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

namespace anisogran::model {
namespace {

CalibrationOptions in_mode(CalibrationMode mode) {
  CalibrationOptions options;
  options.mode = mode;
  return options;
}

// The unloading series is recorded during a continuous decompression; near nu_c its last rows
// are far from equilibrium. Such rows (E_kin/E_el above the bound) leave every relation, and the
// selection says how many and why.
TEST(Calibration, NonEquilibriumRowsAreDroppedAndReported) {
  const SyntheticTruth truth;
  Inputs in = make_inputs(truth, 1, 0.0);
  Series& s = in.compression->series;
  const auto index = [&](const Column& c) {
    return static_cast<std::size_t>(std::find(s.names.begin(), s.names.end(), c.name) -
                                    s.names.begin());
  };
  // The last four unloading rows: moving (E_kin/E_el = 3) and spoiled (C* too low, P* too high),
  // as a decompression leaves them.
  for (std::size_t row = s.rows() - 4; row < s.rows(); ++row) {
    s.columns[index(column::kinetic_energy)][row] = 3.0;
    s.columns[index(column::corrected_coordination_number)][row] -= 0.3;
    s.columns[index(column::scaled_pressure)][row] *= 1.2;
  }
  const Calibration c = calibrate(in.compression, in.moduli, in.shear);
  ASSERT_EQ(c.selections.size(), 1u);
  const RowSelection& selection = c.selections.front();
  EXPECT_EQ(selection.relation, "compression branch");
  EXPECT_EQ(selection.source, "comp.h5");
  EXPECT_EQ(selection.used, 62u - 4u);  // the unloading branch: its 62 rows from the maximum
  std::size_t moving = 0;
  for (const auto& [reason, rows] : selection.dropped)
    if (reason.find("not in equilibrium") != std::string::npos) moving = rows;
  EXPECT_EQ(moving, 4u);
  EXPECT_NE(c.find("compression_branch")->data.find("4 left out (not in equilibrium"),
            std::string::npos)
      << c.find("compression_branch")->data;
  for (const auto& [fit, parameter, expected] : expectations(truth))
    EXPECT_NEAR(c.find(fit)->result[parameter], expected, 1e-6 * std::abs(expected))
        << fit << "/" << parameter;

  // A looser bound lets them in: they move C0 or leave the joint fit degenerate (the test can
  // fail).
  CalibrationOptions loose;
  loose.max_kinetic_ratio = 10.0;
  bool spoiled = false;
  try {
    const Calibration biased = calibrate(in.compression, {}, {}, loose);
    spoiled = std::abs(biased.find("compression_branch")->result["C0"] -
                       truth.compression.coordination_at_jamming) > 1e-3;
  } catch (const Error&) {
    spoiled = true;
  }
  EXPECT_TRUE(spoiled);
}

// Mode paper holds the paper's nu_c = 0.658 of Eq. (B) and g3 = 1.22 (config/paper_values.yaml)
// and F_v^min at the jamming fabric g3 nu_c C0 (1 - phi_c), whatever the data say; mode ours
// holds our own compression branch's nu_c and our fitted g3 instead. Data made with other values
// (nu_c = 0.6595, g3 = 1.25) show that each input is honoured, not refitted.
TEST(Calibration, FixedInputsAreHonoured) {
  SyntheticTruth truth;
  truth.compression.jamming_volume_fraction = 0.6595;
  truth.compression.g3 = 1.25;
  truth.bulk.jamming_volume_fraction = 0.6595;
  truth.bulk.g3 = 1.25;
  const Inputs in = make_inputs(truth, 1, 0.0);

  const Calibration paper =
      calibrate(in.compression, in.moduli, in.shear, in_mode(CalibrationMode::paper));
  EXPECT_EQ(paper.mode, CalibrationMode::paper);
  ASSERT_TRUE(paper.model.bulk && paper.model.compression && paper.model.shear_modulus);
  EXPECT_EQ(paper.model.bulk->jamming_volume_fraction, 0.658);
  EXPECT_EQ(paper.model.bulk->g3, 1.22);
  EXPECT_EQ(paper.model.compression->g3, 1.22);
  EXPECT_EQ(paper.find("isotropic_fabric_scale"), nullptr);  // g3 not fitted
  const FitResult& bulk = paper.find(column::bulk_modulus)->result;
  EXPECT_EQ(bulk.names, (std::vector<std::string>{"p0", "gamma_p"}));
  const CompressionRelations& branch = *paper.model.compression;
  EXPECT_NEAR(branch.jamming_volume_fraction, 0.6595, 1e-6);  // the branch's is always measured
  EXPECT_DOUBLE_EQ(
      paper.model.shear_modulus->fabric_min,
      1.22 * 0.658 * branch.coordination_at_jamming * (1 - branch.rattlers_at_jamming));
  const auto& shear_names = paper.find(column::octahedral_shear_modulus)->result.names;
  EXPECT_EQ(std::count(shear_names.begin(), shear_names.end(), "fabric_min"), 0);

  const Calibration ours =
      calibrate(in.compression, in.moduli, in.shear, in_mode(CalibrationMode::ours));
  ASSERT_TRUE(ours.model.bulk && ours.model.compression && ours.model.shear_modulus);
  EXPECT_DOUBLE_EQ(ours.model.bulk->jamming_volume_fraction,
                   ours.model.compression->jamming_volume_fraction);
  EXPECT_NEAR(ours.model.compression->g3, 1.25, 1e-9);
  // With the data's own inputs the noise-free B is recovered exactly.
  EXPECT_NEAR(ours.model.bulk->p0, truth.bulk.p0, 1e-6 * truth.bulk.p0);
  EXPECT_NEAR(ours.model.bulk->gamma_p, truth.bulk.gamma_p, 1e-6 * truth.bulk.gamma_p);
  EXPECT_DOUBLE_EQ(ours.model.shear_modulus->fabric_min,
                   1.25 * ours.model.compression->jamming_volume_fraction *
                       ours.model.compression->coordination_at_jamming *
                       (1 - ours.model.compression->rattlers_at_jamming));
  // The paper's held nu_c is not the data's: its p0 differs from the truth (the test can fail).
  EXPECT_GT(std::abs(paper.model.bulk->p0 - truth.bulk.p0), 1e-3 * truth.bulk.p0);
}

// A random anisotropy off the shear path (the preparation's, at small N) enlarges the magnitude
// F_dev but not the moduli A_1, A_2, which follow the path component: modes paper and ours read
// the path component from the tables' tensors and recover a_I, a_II exactly; the magnitude
// reading beside them (and mode free) reads them low.
TEST(Calibration, AnisotropyCoefficientsFromThePathComponentOfTheFabric) {
  SyntheticTruth truth;
  truth.off_path_fabric = 0.03;
  // F_v^min at the jamming fabric, which mode ours holds it at
  const CompressionRelations& c = truth.compression;
  truth.shear.fabric_min =
      c.g3 * c.jamming_volume_fraction * c.coordination_at_jamming * (1 - c.rattlers_at_jamming);
  const Inputs in = make_inputs(truth, 1, 0.0);
  const Calibration ours = calibrate(in.compression, in.moduli, {}, in_mode(CalibrationMode::ours));
  EXPECT_NEAR(*ours.model.a_I, truth.a_I, 1e-9);
  EXPECT_NEAR(*ours.model.a_II, truth.a_II, 1e-9);
  const NamedFit* magnitude =
      ours.find(std::string(column::first_anisotropy_modulus) + kMagnitudeSuffix);
  ASSERT_NE(magnitude, nullptr);
  EXPECT_LT(magnitude->result["a_I"], 0.95 * truth.a_I);
  EXPECT_NEAR(ours.model.shear_modulus->g_I, truth.shear.g_I, 1e-6 * truth.shear.g_I);

  CalibrationOptions free_options;
  free_options.g3 = truth.compression.g3;
  const Calibration free = calibrate(in.compression, in.moduli, {}, free_options);
  EXPECT_NEAR(*free.model.a_I, magnitude->result["a_I"], 1e-12);
}

// F_dev rises with a known rate, overshoots and settles on a lower plateau (as a sheared packing
// does): the fit over the rise recovers the rate and the saturation exactly, the peak and the
// plateau are reported as measured; one exponential over the whole series (mode free) does not
// recover the rate.
TEST(Calibration, RiseWindowRecoversTheRateOfACurveWithAnOvershoot) {
  const double saturation = 0.12, rate = 40.0, start = 0.01, drop = 0.015, turn = 0.11;
  const double nu = 0.706;
  Series s;
  for (const Column& c : {column::deviatoric_strain, column::volume_fraction, column::stress_ratio,
                          column::deviatoric_fabric})
    s.add_column(c);
  const auto rise = [&](double e) {
    return saturation - (saturation - start) * std::exp(-rate * e);
  };
  for (int i = 0; i <= 400; ++i) {
    const double e = 0.4 * i / 400.0;
    const double value = e <= turn ? rise(e) : rise(e) - drop * (1 - std::exp(-(e - turn) / 0.04));
    s.append_row({e, nu, 1.4 * value, value});
  }
  const SourcedSeries series{"shear.h5", s};
  const Calibration ours = calibrate({}, {}, {series}, in_mode(CalibrationMode::ours));
  ASSERT_EQ(ours.model.evolution.size(), 1u);
  EXPECT_NEAR(ours.model.evolution[0].fabric_rate, rate, 1e-6 * rate);
  EXPECT_NEAR(ours.model.evolution[0].deviatoric_fabric_max, saturation, 1e-9);
  EXPECT_NEAR(ours.model.evolution[0].stress_ratio_max, 1.4 * saturation, 1e-9);
  ASSERT_EQ(ours.curves.size(), 1u);
  const CurveShape& shape = ours.curves[0].fabric;
  EXPECT_GT(shape.peak, shape.plateau + 0.8 * drop);
  EXPECT_GT(shape.peak_strain, turn - 0.005);
  EXPECT_LT(shape.peak_strain, turn + 0.03);
  EXPECT_NEAR(shape.plateau, saturation - drop, 0.1 * drop);
  EXPECT_NE(ours.find("deviatoric_fabric_evolution")->data.find("the rise, eps_dev <= 0.1"),
            std::string::npos);

  const Calibration free = calibrate({}, {}, {series});
  EXPECT_GT(std::abs(free.model.evolution[0].fabric_rate - rate), 0.05 * rate);
  EXPECT_TRUE(free.curves.empty());
}

// A rise that has not bent within the window (rate 3 over eps_dev <= 0.1: 26 % of the way to
// saturation) cannot determine the saturation; the fit then takes the whole series, with a note.
TEST(Calibration, ARiseThatDoesNotBendIsFittedOverTheWholeSeries) {
  Series s;
  for (const Column& c : {column::deviatoric_strain, column::volume_fraction, column::stress_ratio,
                          column::deviatoric_fabric})
    s.add_column(c);
  for (int i = 0; i <= 400; ++i) {
    const double e = 0.4 * i / 400.0;
    const double value = 0.3 * (1 - std::exp(-3.0 * e));
    s.append_row({e, 0.78, value, value});
  }
  const Calibration ours =
      calibrate({}, {}, {SourcedSeries{"slow.h5", s}}, in_mode(CalibrationMode::ours));
  EXPECT_NEAR(ours.model.evolution[0].fabric_rate, 3.0, 1e-6);
  EXPECT_NEAR(ours.model.evolution[0].deviatoric_fabric_max, 0.3, 1e-9);
  EXPECT_NE(ours.find("deviatoric_fabric_evolution")->data.find("the whole series"),
            std::string::npos);
  bool noted = false;
  for (const auto& note : ours.notes)
    noted = noted || (note.find("slow.h5: F_dev over the rise") != std::string::npos &&
                      note.find("does not determine its saturation") != std::string::npos);
  EXPECT_TRUE(noted);
}

// The realizations' series at one volume fraction are averaged before the fit (one entry, the
// count recorded); mode free fits each series alone.
TEST(Calibration, SeriesAtOneVolumeFractionAreAveragedBeforeTheRiseFit) {
  const SyntheticTruth truth;
  SyntheticData first(1, 0.02), second(2, 0.02);
  const std::vector<SourcedSeries> shear{{"r1/shear.h5", first.shear(truth, 0.711)},
                                         {"r2/shear.h5", second.shear(truth, 0.711)}};
  const Calibration ours = calibrate({}, {}, shear, in_mode(CalibrationMode::ours));
  ASSERT_EQ(ours.model.evolution.size(), 1u);
  ASSERT_EQ(ours.curves.size(), 1u);
  EXPECT_EQ(ours.curves[0].series, 2u);
  EXPECT_NE(ours.find("deviatoric_fabric_evolution")->data.find("mean of 2 series"),
            std::string::npos);
  EXPECT_NEAR(ours.model.evolution[0].deviatoric_fabric_max, 0.124, 0.01);
  const Calibration free = calibrate({}, {}, shear);
  EXPECT_EQ(free.model.evolution.size(), 2u);
}

TEST(Calibration, ModesByName) {
  for (CalibrationMode mode :
       {CalibrationMode::paper, CalibrationMode::ours, CalibrationMode::free})
    EXPECT_EQ(calibration_mode(to_string(mode)), mode);
  expect_error([] { calibration_mode("mine"); }, {"'mine'", "paper, ours or free"});
}

}  // namespace
}  // namespace anisogran::model
