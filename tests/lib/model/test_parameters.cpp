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

TEST(Parameters, YamlRoundTripIsExact) {
  const testing::SyntheticTruth truth;
  testing::SyntheticData data(3, 0.01);
  std::vector<SourcedSeries> moduli, shear;
  for (double nu : truth.volume_fractions) {
    moduli.push_back({"m", data.moduli(truth, nu)});
    shear.push_back({"s", data.shear(truth, nu)});
  }
  const Calibration c = calibrate(SourcedSeries{"c", data.compression(truth)}, moduli, shear);
  testing::ScratchDir dir;
  {
    std::ofstream out(dir.file("p.yaml"));
    out << calibration_yaml(c,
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

  const Series s = calibration_series(c, "yaml");
  std::size_t parameters = 0;
  for (const auto& fit : c.fits) parameters += fit.result.names.size();
  EXPECT_EQ(s.rows(), parameters);

  const auto rows = paper_comparison(c);
  EXPECT_NE(comparison_markdown(rows).find("| a_I (Eq. (A_1)) | 1"), std::string::npos);
}

TEST(Parameters, ComparisonShowsBetaFAtBothOfThePapersVolumeFractions) {
  // The paper states beta_F at nu = 0.711 (section 5) and at 0.706 (Fig. LONG), the volume
  // fraction of our shear series; both rows show our value beside the paper's, and say that
  // ours is one exponential over the whole series and the paper's the Refs.' relations.
  const testing::SyntheticTruth truth;
  testing::SyntheticData data(3, 0.01);
  std::vector<SourcedSeries> shear;
  for (double nu : truth.volume_fractions) shear.push_back({"s", data.shear(truth, nu)});
  const Calibration c = calibrate(SourcedSeries{"c", data.compression(truth)}, {}, shear);
  const auto row = [&](const std::string& quantity) {
    for (const ComparisonRow& r : paper_comparison(c))
      if (r.quantity == quantity) return r;
    ADD_FAILURE() << "no row " << quantity;
    return ComparisonRow{};
  };
  const ComparisonRow at_0711 = row("beta_F at nu = 0.711 (exponential over the whole series)");
  EXPECT_EQ(at_0711.paper_text, "40.04 (Refs.' relations)");
  EXPECT_NE(at_0711.fitted.find("(series at 0.711)"), std::string::npos) << at_0711.fitted;
  const ComparisonRow at_0706 = row("beta_F at nu = 0.706 (exponential over the whole series)");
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
    out << calibration_yaml(c,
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

}  // namespace
}  // namespace anisogran::model
