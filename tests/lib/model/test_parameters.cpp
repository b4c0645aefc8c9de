// The parameters file: what fit writes, predict reads back unchanged.
#include <gtest/gtest.h>

#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/types.hpp"
#include "lib/model/synthetic_data.hpp"
#include "model/parameters.hpp"
#include "support/test_support.hpp"

namespace anisogran::model {
namespace {

// Every fit's data, made from the paper's parameters (tests/lib/model/synthetic_data.hpp).
Calibration synthetic_calibration(double noise, CalibrationMode mode = CalibrationMode::free) {
  const testing::SyntheticTruth truth;
  testing::SyntheticData data(3, noise);
  std::vector<SourcedSeries> moduli, shear;
  for (double nu : truth.volume_fractions) {
    moduli.push_back({"m", data.moduli(truth, nu)});
    shear.push_back({"s", data.shear(truth, nu)});
  }
  CalibrationOptions options;
  options.mode = mode;
  return calibrate(SourcedSeries{"c", data.compression(truth)}, moduli, shear, options);
}

TEST(Parameters, YamlRoundTripIsExact) {
  const Calibration c = synthetic_calibration(0.01);
  testing::ScratchDir dir;
  {
    std::ofstream out(dir.file("p.yaml"));
    out << calibration_yaml({c},
                            Provenance{"fit", "0.1.0", "fit ...", "2024-01-01T00:00:00Z", {}, {}});
  }
  const ModelParameters m = read_parameters_yaml(dir.file("p.yaml"));
  EXPECT_EQ(m.bulk->p0, c.model.bulk->p0);
  EXPECT_EQ(m.bulk->jamming_volume_fraction, c.model.bulk->jamming_volume_fraction);
  EXPECT_EQ(m.bulk->pressure_exponent, 1.0);
  EXPECT_EQ(m.compression->coordination_exponent, c.model.compression->coordination_exponent);
  EXPECT_EQ(*m.a_II, *c.model.a_II);
  EXPECT_EQ(m.shear_modulus->g_I, c.model.shear_modulus->g_I);
  ASSERT_EQ(m.evolution.size(), 5u);
  EXPECT_EQ(m.evolution[1].fabric_rate, c.model.evolution[1].fabric_rate);
  EXPECT_EQ(m.fabric_rate_vs_nu->decay, c.model.fabric_rate_vs_nu->decay);

  const Series s = calibration_series({c}, "yaml");
  std::size_t parameters = 0;
  for (const auto& fit : c.fits) parameters += fit.result.names.size();
  EXPECT_EQ(s.rows(), parameters);

  const auto rows = paper_comparison({c});
  EXPECT_NE(comparison_markdown(rows).find("| a_I (Eq. (A_1)) | 1"), std::string::npos);
}

TEST(Parameters, ComparisonShowsBetaFAtBothOfThePapersVolumeFractions) {
  // The paper states beta_F at nu = 0.711 (section 5) and at 0.706 (Fig. LONG), the volume
  // fraction of our shear series; both rows show our value beside the paper's, and say that
  // the paper's come from the Refs.' relations.
  const testing::SyntheticTruth truth;
  testing::SyntheticData data(3, 0.01);
  std::vector<SourcedSeries> shear;
  for (double nu : truth.volume_fractions) shear.push_back({"s", data.shear(truth, nu)});
  const Calibration c = calibrate(SourcedSeries{"c", data.compression(truth)}, {}, shear);
  const auto row = [&](const std::string& quantity) {
    for (const ComparisonRow& r : paper_comparison({c}))
      if (r.quantity == quantity) return r;
    ADD_FAILURE() << "no row " << quantity;
    return ComparisonRow{};
  };
  const ComparisonRow at_0711 = row("beta_F at nu = 0.711");
  EXPECT_EQ(at_0711.paper_text, "40.04 (Refs.' relations)");
  EXPECT_NE(at_0711.fitted.find("(series at 0.711)"), std::string::npos) << at_0711.fitted;
  const ComparisonRow at_0706 = row("beta_F at nu = 0.706");
  EXPECT_EQ(at_0706.paper_text, "39 (Fig. LONG, Refs.' relations)");
  // No series at 0.706 here: the fitted nu-relation, evaluated there.
  std::ostringstream expected;
  expected << std::setprecision(4) << evolution_at(c.model, 0.706).fabric_rate << " (nu-relation)";
  EXPECT_EQ(at_0706.fitted, expected.str());
  EXPECT_EQ(row("F_dev^max at nu = 0.706").paper_text, "0.12 (Fig. LONG)");
}

// Hertz's exponent travels to predict; a file without it (written before it was recorded) is the
// linear law's.
TEST(Parameters, PressureExponentRoundTripsAndDefaultsToTheLinearLaws) {
  Calibration c;
  c.model.bulk = BulkParameters{0.0425, 0.2, 0.658, 1.22, 1.5};
  testing::ScratchDir dir;
  {
    std::ofstream out(dir.file("p.yaml"));
    out << calibration_yaml({c},
                            Provenance{"fit", "0.1.0", "fit ...", "2024-01-01T00:00:00Z", {}, {}});
  }
  EXPECT_EQ(read_parameters_yaml(dir.file("p.yaml")).bulk->pressure_exponent, 1.5);
  {
    std::ofstream out(dir.file("old.yaml"));
    out << "format: anisogran-model-parameters\nformat_version: 1\nmodel:\n  bulk_modulus: {p0: "
           "0.0425, gamma_p: 0.2, nu_c: 0.658, g3: 1.22}\n";
  }
  EXPECT_EQ(read_parameters_yaml(dir.file("old.yaml")).bulk->pressure_exponent, 1.0);
}

TEST(Parameters, MalformedFilesNameTheKey) {
  testing::ScratchDir dir;
  {
    std::ofstream out(dir.file("p.yaml"));
    out << "format: anisogran-model-parameters\nformat_version: 1\nmodel:\n  bulk_modulus: {p0: "
           "1}\n";
  }
  try {
    read_parameters_yaml(dir.file("p.yaml"));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.bulk_modulus.gamma_p"), std::string::npos)
        << e.what();
  }
  {
    std::ofstream out(dir.file("q.yaml"));
    out << "scene: {}\n";
  }
  EXPECT_THROW(read_parameters_yaml(dir.file("q.yaml")), Error);
}

// The verdict of Table 1: within twice the combined standard error (ours and the paper's ±), or
// within 10 % of the paper's value where the paper writes "≈"; a range agrees from either end.
TEST(Parameters, PaperVerdict) {
  const PaperReference exact{130.0, 3.0, false, std::nullopt};
  EXPECT_EQ(paper_verdict(125.0, 2.0, exact), "yes");  // 5 <= 2 hypot(2, 3) = 7.2
  EXPECT_EQ(paper_verdict(120.0, 2.0, exact), "no (-7.7 %)");
  const PaperReference about{0.2, std::nullopt, true, std::nullopt};
  EXPECT_EQ(paper_verdict(0.19, 0.0, about), "yes");  // 5 %
  EXPECT_EQ(paper_verdict(0.17, 0.001, about), "no (-15 %)");
  EXPECT_EQ(paper_verdict(0.17, 0.02, about), "yes");  // within twice its own error
  const PaperReference range{0.658, std::nullopt, false, 0.6646};
  EXPECT_EQ(paper_verdict(0.661, 0.0, range), "yes");
  EXPECT_EQ(paper_verdict(0.6665, 0.0005, range), "no (+0.29 %)");
  EXPECT_EQ(paper_verdict(0.6652, 0.0005, range), "yes");
}

// Every calibration in the table, the held inputs marked and not counted, the count below it.
TEST(Parameters, ComparisonOfSeveralCalibrationsCountsTheirAgreements) {
  const std::vector<Calibration> calibrations{synthetic_calibration(0.0, CalibrationMode::paper),
                                              synthetic_calibration(0.0, CalibrationMode::ours)};
  const auto rows = paper_comparison(calibrations);
  int held_paper = 0, counted_paper = 0, counted_ours = 0;
  for (const ComparisonRow& r : rows) {
    if (r.calibration == "paper" && r.held) {
      ++held_paper;
      EXPECT_EQ(r.verdict, "input") << r.quantity;
    }
    if (r.counted && !r.held && r.value && r.reference)
      ++(r.calibration == "paper" ? counted_paper : counted_ours);
  }
  EXPECT_EQ(held_paper, 3);  // nu_c of Eq. (B), g3, F_v^min
  EXPECT_EQ(counted_paper, 17);
  EXPECT_EQ(counted_ours, 18);
  const std::string markdown = comparison_markdown(rows);
  EXPECT_NE(markdown.find("| paper (± standard error) | agrees | ours (± standard error) |"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("0.658 (held: the paper's)"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find(agreement_count(rows)), std::string::npos);
  EXPECT_NE(agreement_count(rows).find("ours "), std::string::npos);
  const std::string csv = comparison_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "quantity,calibration," + std::string(column::value) + "," +
                std::string(column::standard_error) +
                ",fitted,held,counted,paper_table,paper_text,paper_value,paper_error,"
                "paper_approximate,paper_high,verdict");
}

}  // namespace
}  // namespace anisogran::model
