// DEM strain probes on a small jammed packing (N = 300, w = 3, nu = 0.70, compressed fast and
// relaxed with FIRE): zero strain gives exactly zero, the response is linear and odd in the
// strain below the elastic limit, load-unload returns to the reference, and the moduli of
// Eq. (eqnarray:moduli) converge to the linear-response moduli as the amplitude decreases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "lib/engine/engine_fixtures.hpp"
#include "measures/invariants.hpp"
#include "probes/strain_probe.hpp"
#include "protocols/compression.hpp"
#include "support/shared_state.hpp"

namespace anisogran {
namespace {

// The elastic-range tests need a packing in which no contact opens or closes under probes of
// up to kElasticAmplitude. Whether a given small packing is one depends on its realization
// (a contact of almost no overlap opens under any extension), and the realization on the
// round-off of the whole preparation (docs/engine.md, "Skin: speed only"), so the fixture
// takes the first seed whose packing is elastic there, rather than relying on one seed.
constexpr double kElasticAmplitude = 2e-6;

struct ElasticPacking {
  std::unique_ptr<PackingState> compressed;
  std::unique_ptr<StrainProbe> probe;
  bool elastic = false;  // false: no seed gave an elastic packing (probe is the last seed's)
};

// N = 300, w = 3, compressed fast to nu = 0.70 under `scene` and relaxed with FIRE; the elastic
// packing is searched for once per ctest run and shared under `name` (shared_state).
ElasticPacking elastic_packing(const Scene& scene, const std::string& name) {
  CompressionOptions compression;
  compression.target_volume_fraction = 0.70;
  compression.volumetric_strain_rate = 1000.0;  // fast: only the relaxed end state matters
  compression.relax_at_end = true;
  compression.relax_method = RelaxMethod::fire;
  compression.quiet = true;
  ElasticPacking packing;
  const std::optional<PackingState> elastic =
      testing::shared_state(name, [&]() -> std::optional<PackingState> {
        for (std::uint64_t seed = 7; seed < 17; ++seed) {
          const PackingState gas = testing::random_packing(300, 3.0, 0.35, seed, true);
          packing.compressed =
              std::make_unique<PackingState>(compress_isotropically(gas, scene, compression).state);
          packing.probe = std::make_unique<StrainProbe>(*packing.compressed, scene);
          if (!probe_moduli(*packing.probe, kElasticAmplitude).contacts_changed())
            return *packing.compressed;
        }
        return std::nullopt;  // the probe is the last seed's
      });
  if (elastic) {
    packing.compressed = std::make_unique<PackingState>(*elastic);
    packing.probe = std::make_unique<StrainProbe>(*packing.compressed, scene);
    packing.elastic = true;
  }
  return packing;
}

class StrainProbeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_unique<Scene>(testing::paper_scene());
    ElasticPacking packing = elastic_packing(*scene_, "strain_probe_paper");
    compressed_ = std::move(packing.compressed);
    probe_ = std::move(packing.probe);
    if (!packing.elastic) FAIL() << "no packing of seeds 7-16 is elastic at " << kElasticAmplitude;
  }
  static void TearDownTestSuite() {
    probe_.reset();
    compressed_.reset();
    scene_.reset();
  }
  static const StrainProbe& probe() { return *probe_; }

  static std::unique_ptr<Scene> scene_;
  static std::unique_ptr<PackingState> compressed_;
  static std::unique_ptr<StrainProbe> probe_;
};

std::unique_ptr<Scene> StrainProbeTest::scene_;
std::unique_ptr<PackingState> StrainProbeTest::compressed_;
std::unique_ptr<StrainProbe> StrainProbeTest::probe_;

TEST(ProbeDirection, IsAUnitIsotropicOrDeviatoricStrain) {
  const Vec3 iso = probe_direction(ProbeMode::isotropic);
  EXPECT_DOUBLE_EQ(iso.sum(), 1.0);  // 3 delta eps_v = 1
  EXPECT_DOUBLE_EQ(deviatoric_magnitude(Mat3(iso.asDiagonal())), 0.0);
  const Vec3 dev = probe_direction(ProbeMode::deviatoric);
  EXPECT_DOUBLE_EQ(dev.sum(), 0.0);                                       // volume conserving
  EXPECT_NEAR(deviatoric_magnitude(Mat3(dev.asDiagonal())), 1.0, 1e-15);  // delta eps_dev = 1
  EXPECT_GT(dev[1], 0.0);  // y compresses, as on the shear path
  EXPECT_EQ(parse_probe_mode("deviatoric"), ProbeMode::deviatoric);
  try {
    parse_probe_mode("shear");
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'isotropic' or 'deviatoric'"), std::string::npos);
  }
}

TEST(ProbeResponse, CountsOpenedAndClosedPairsEvenWhenTheirNumberIsUnchanged) {
  const auto pair = [](std::int32_t i, std::int32_t j) {
    Contact c;
    c.i = i;
    c.j = j;
    c.branch = Vec3::UnitX();
    return c;
  };
  const ContactList before{pair(0, 1), pair(0, 2), pair(1, 3)};
  const ContactList after{pair(0, 1), pair(1, 2), pair(1, 3)};  // (0,2) opened, (1,2) closed
  Measurement reference, probed;
  reference.scaled_pressure = 0.25;
  probed.scaled_pressure = 0.75;
  reference.contact_pairs = probed.contact_pairs = 3;
  const ProbeResponse r = probe_response(reference, before, probed, after);
  EXPECT_EQ(r.contacts_opened, 1);
  EXPECT_EQ(r.contacts_closed, 1);
  EXPECT_EQ(r.contact_pairs, 0);
  EXPECT_TRUE(r.contacts_changed());
  EXPECT_DOUBLE_EQ(r.scaled_pressure, 0.5);
  EXPECT_FALSE(probe_response(reference, before, reference, before).contacts_changed());
  EXPECT_THROW(probe_response(reference, {pair(1, 3), pair(0, 1)}, probed, after), Error);
}

TEST(ModuliFromResponses, AreTheRatiosOfEquationModuli) {
  ProbeResponse isotropic, deviatoric;
  isotropic.scaled_pressure = 4e-6;
  isotropic.scaled_deviatoric_stress = 1e-7;
  deviatoric.scaled_pressure = -2e-7;
  deviatoric.scaled_deviatoric_stress = 3e-6;
  isotropic.scaled_path_deviatoric_stress = 2e-7;
  deviatoric.scaled_path_deviatoric_stress = 5e-6;
  const ElasticModuli m =
      moduli_from_responses(isotropic, 1e-5, deviatoric, -1e-5, DeviatoricReading::magnitude);
  EXPECT_DOUBLE_EQ(m.bulk_modulus, 0.4);
  EXPECT_DOUBLE_EQ(m.second_anisotropy_modulus, 0.01);
  EXPECT_DOUBLE_EQ(m.first_anisotropy_modulus, 0.02);
  EXPECT_DOUBLE_EQ(m.octahedral_shear_modulus, -0.3);
  const ElasticModuli path = moduli_from_responses(isotropic, 1e-5, deviatoric, -1e-5);
  EXPECT_DOUBLE_EQ(path.bulk_modulus, 0.4);
  EXPECT_DOUBLE_EQ(path.first_anisotropy_modulus, 0.02);
  EXPECT_DOUBLE_EQ(path.second_anisotropy_modulus, 0.02);
  EXPECT_DOUBLE_EQ(path.octahedral_shear_modulus, -0.5);
  EXPECT_THROW(moduli_from_responses(isotropic, 0.0, deviatoric, 1e-5), Error);
}

// The reference is relaxed until a fresh simulation of it takes no relaxation step, and a zero
// strain applies nothing: the probed state is the reference bit for bit, so the response is
// exactly zero, not merely zero to the relaxation tolerance.
TEST_F(StrainProbeTest, ZeroStrainGivesExactlyZeroResponse) {
  const ProbeResult r = probe().probe(ProbeMode::isotropic, 0.0);
  EXPECT_EQ(r.loading.strain_steps, 0);
  EXPECT_EQ(r.loading.relaxation.steps, 0);
  EXPECT_EQ(r.loading.response.scaled_pressure, 0.0);
  EXPECT_EQ(r.loading.response.scaled_deviatoric_stress, 0.0);
  EXPECT_EQ(r.loading.response.isotropic_fabric, 0.0);
  EXPECT_EQ(r.loading.response.deviatoric_fabric, 0.0);
  EXPECT_FALSE(r.loading.response.contacts_changed());
  EXPECT_THROW(probe_moduli(probe(), 0.0), Error);  // a modulus needs a strain to divide by
  EXPECT_THROW(probe().probe(ProbeMode::deviatoric, std::nan("")), Error);
}

TEST_F(StrainProbeTest, ReferenceIsJammedAndRelaxedToTheProbeTolerance) {
  const Measurement& m = probe().reference_measurement();
  EXPECT_NEAR(m.volume_fraction, 0.70, 1e-12);
  EXPECT_GT(m.coordination.corrected_coordination_number, 6.0);  // isostatic: C* = 6
  EXPECT_EQ(probe().reference_relaxation().stopped_by, RelaxStop::equilibrium);
  EXPECT_LT(probe().reference_relaxation().ratios.force_ratio, probe_relax_criteria().force_ratio);
}

TEST_F(StrainProbeTest, AppliesTheRequestedStrainAndRelaxes) {
  const double a = 1e-6;
  for (ProbeMode mode : {ProbeMode::isotropic, ProbeMode::deviatoric}) {
    const ProbeResult r = probe().probe(mode, -a);
    const Vec3 strain = r.loading.measurement.box_strain - probe().reference().box.strain;
    // The box strain is about 0.23 per axis: its differences carry round-off of about 1e-16.
    EXPECT_NEAR((strain - (-a) * probe_direction(mode)).norm(), 0.0, 1e-15);
    EXPECT_EQ(r.loading.strain_steps, probe().options().probe_steps);
    EXPECT_EQ(r.loading.relaxation.stopped_by, RelaxStop::equilibrium);
    EXPECT_GT(r.loading.relaxation.steps, 0);  // the strain unbalances the forces
  }
  // Compression raises the pressure: B > 0.
  EXPECT_GT(probe().probe(ProbeMode::isotropic, a).loading.response.scaled_pressure, 0.0);
}

// Below the elastic limit (no contact opens or closes) the relaxed response is linear in the
// strain: the responses to a and 2a differ by a factor 2, here to better than 1e-3 of the
// larger stress response of the probe (the error is O(a) curvature plus the relaxation error).
TEST_F(StrainProbeTest, ResponseIsLinearInTheAmplitude) {
  const double a = 1e-6;
  for (ProbeMode mode : {ProbeMode::isotropic, ProbeMode::deviatoric}) {
    const ProbeResponse once = probe().probe(mode, a).loading.response;
    const ProbeResponse twice = probe().probe(mode, 2 * a).loading.response;
    ASSERT_FALSE(twice.contacts_changed()) << to_string(mode);
    const double scale =
        std::max(std::abs(twice.scaled_pressure), std::abs(twice.scaled_deviatoric_stress));
    EXPECT_NEAR(twice.scaled_pressure, 2 * once.scaled_pressure, 1e-3 * scale) << to_string(mode);
    EXPECT_NEAR(twice.scaled_deviatoric_stress, 2 * once.scaled_deviatoric_stress, 1e-3 * scale)
        << to_string(mode);
  }
}

// The paper's check: probes of opposite sign give the same moduli in the elastic range.
TEST_F(StrainProbeTest, OppositeSignsAgreeInTheElasticRange) {
  const ProbeModuli m = probe_moduli(probe(), 1e-6);
  ASSERT_FALSE(m.contacts_changed());
  const double tolerance = 1e-3 * m.central.bulk_modulus;
  EXPECT_NEAR(m.plus.bulk_modulus, m.minus.bulk_modulus, tolerance);
  EXPECT_NEAR(m.plus.first_anisotropy_modulus, m.minus.first_anisotropy_modulus, tolerance);
  EXPECT_NEAR(m.plus.second_anisotropy_modulus, m.minus.second_anisotropy_modulus, tolerance);
  EXPECT_NEAR(m.plus.octahedral_shear_modulus, m.minus.octahedral_shear_modulus, tolerance);
  EXPECT_DOUBLE_EQ(m.central.bulk_modulus, 0.5 * (m.plus.bulk_modulus + m.minus.bulk_modulus));
}

// Linear response is the zero-amplitude limit of the relaxed DEM probe on the same reference.
// The DEM error is the relaxation error (about force tolerance / (a B / P*)) plus O(a) per sign
// and O(a^2) central: at a = 1e-6 every central modulus lies within 1e-4 B of linear response,
// and the per-sign moduli are closer at 1e-6 than at 1e-4.
// The central moduli of probes of amplitude 1e-6 against linear response with the scene's law,
// within 1e-4 B; returns the linear response.
LinearResponse expect_moduli_match_linear_response(const StrainProbe& probe, const Scene& scene) {
  const LinearResponse linear =
      linear_response(probe.reference(), probe.reference_contacts(), *scene.normal);
  const ProbeModuli small = probe_moduli(probe, 1e-6);
  EXPECT_FALSE(small.contacts_changed());
  const double tolerance = 1e-4 * linear.bulk_modulus;
  // Path-projected deviatoric response (the default reading) ...
  const ElasticModuli& path = linear.path_projected;
  EXPECT_NEAR(small.central.bulk_modulus, path.bulk_modulus, tolerance);
  EXPECT_NEAR(small.central.first_anisotropy_modulus, path.first_anisotropy_modulus, tolerance);
  EXPECT_NEAR(small.central.second_anisotropy_modulus, path.second_anisotropy_modulus, tolerance);
  EXPECT_NEAR(small.central.octahedral_shear_modulus, path.octahedral_shear_modulus, tolerance);
  // ... and the Eq. (devQ) magnitude's change, the same definition on both sides.
  const ElasticModuli& magnitude = small.magnitude_central;
  EXPECT_NEAR(magnitude.second_anisotropy_modulus, linear.second_anisotropy_modulus, tolerance);
  EXPECT_NEAR(magnitude.octahedral_shear_modulus, linear.octahedral_shear_modulus, tolerance);
  ::testing::Test::RecordProperty(
      "bulk_modulus_relative_difference",
      std::to_string(small.central.bulk_modulus / path.bulk_modulus - 1.0));
  ::testing::Test::RecordProperty(
      "shear_modulus_relative_difference",
      std::to_string(small.central.octahedral_shear_modulus / path.octahedral_shear_modulus - 1.0));
  return linear;
}

TEST_F(StrainProbeTest, ModuliConvergeToLinearResponse) {
  const LinearResponse linear = expect_moduli_match_linear_response(probe(), *scene_);
  const ElasticModuli& path = linear.path_projected;
  const ProbeModuli small = probe_moduli(probe(), 1e-6);
  const ProbeModuli large = probe_moduli(probe(), 1e-4);
  EXPECT_LT(std::abs(small.plus.bulk_modulus - path.bulk_modulus),
            std::abs(large.plus.bulk_modulus - path.bulk_modulus));
  EXPECT_LT(std::abs(small.plus.octahedral_shear_modulus - path.octahedral_shear_modulus),
            std::abs(large.plus.octahedral_shear_modulus - path.octahedral_shear_modulus));
}

// The same for Hertz's law (config/scenes/hertz.yaml): the linear response takes df/d(delta) and
// f/|l| of each contact at its own overlap, the DEM probe integrates the law itself.
TEST(HertzStrainProbe, ModuliConvergeToLinearResponse) {
  const Scene scene = testing::hertz_scene(0.9);
  const ElasticPacking packing = elastic_packing(scene, "strain_probe_hertz");
  ASSERT_TRUE(packing.elastic) << "no packing of seeds 7-16 is elastic at " << kElasticAmplitude;
  const LinearResponse linear = expect_moduli_match_linear_response(*packing.probe, scene);
  EXPECT_GT(linear.bulk_modulus, 0.0);
  EXPECT_GT(linear.octahedral_shear_modulus, 0.0);
}

// Figure "elas": an elastic probe loaded and unloaded returns to the reference stress, to the
// stress error of a relaxation: a state whose residual forces are below tol <f> has stresses
// within about tol P* of equilibrium (here 2e-11, a few 1e-4 of the loaded response); the path
// series runs from 0 to a and back to 0.
TEST_F(StrainProbeTest, LoadThenUnloadReturnsToTheReference) {
  const double a = 1e-6;
  SeriesRecorder path = probe_path_recorder();
  const ProbeResult r = probe().load_unload(ProbeMode::deviatoric, a, &path);
  ASSERT_TRUE(r.unloading.has_value());
  EXPECT_FALSE(r.unloading->response.contacts_changed());
  const double loaded = std::abs(r.loading.response.scaled_deviatoric_stress);
  EXPECT_GT(loaded, 0.0);
  const double relaxation_error = 10 * probe().options().relax_criteria.force_ratio *
                                  probe().reference_measurement().scaled_pressure;
  EXPECT_LT(relaxation_error, 1e-2 * loaded);  // the check below means something
  EXPECT_LT(std::abs(r.unloading->response.scaled_deviatoric_stress), relaxation_error);
  EXPECT_LT(std::abs(r.unloading->response.scaled_pressure), relaxation_error);

  const Series& s = path.series();
  const auto& half = s.column(column::half);
  const auto& applied = s.column(column::applied_strain);
  const auto& relaxed = s.column(column::relaxed);
  ASSERT_GT(s.rows(), 40u);
  EXPECT_EQ(half.front(), 0.0);
  EXPECT_EQ(half.back(), 1.0);
  EXPECT_EQ(applied.front(), 0.0);
  EXPECT_NEAR(applied.back(), 0.0, 1e-15);
  EXPECT_EQ(relaxed.back(), 1.0);
  EXPECT_NEAR(*std::max_element(applied.begin(), applied.end()), a, 1e-15);
  for (double p : s.column(column::probe_strain)) EXPECT_EQ(p, a);
}

// ProbeOptions::progress sees the simulation every kProbeProgressInterval steps through both
// halves and their relaxations (the tool's progress lines), and watching changes nothing.
TEST_F(StrainProbeTest, ProgressIsReportedThroughoutALoadUnloadProbeWithoutChangingIt) {
  ProbeOptions options = probe().options();
  options.probe_steps = 4000;
  std::vector<std::int64_t> steps;
  options.progress = [&](const Simulation& s) { steps.push_back(s.step()); };
  const StrainProbe watched(probe().reference(), probe().scene(), options);
  options.progress = {};
  const StrainProbe plain(probe().reference(), probe().scene(), options);
  const double a = 1e-6;
  const ProbeResult with = watched.load_unload(ProbeMode::isotropic, a);
  const ProbeResult without = plain.load_unload(ProbeMode::isotropic, a);
  ASSERT_TRUE(with.unloading.has_value());
  const std::int64_t strain_steps = with.loading.strain_steps + with.unloading->strain_steps;
  const std::int64_t all_steps =
      strain_steps + with.loading.relaxation.steps + with.unloading->relaxation.steps;
  EXPECT_EQ(strain_steps, 8000);
  // one call per kProbeProgressInterval steps, up to one lost at each of the four stage ends
  EXPECT_GE(static_cast<std::int64_t>(steps.size()), all_steps / kProbeProgressInterval - 4);
  EXPECT_LE(static_cast<std::int64_t>(steps.size()), all_steps / kProbeProgressInterval + 4);
  for (std::size_t i = 0; i < steps.size(); ++i)
    EXPECT_EQ(steps[i] % kProbeProgressInterval, 0) << i;
  EXPECT_EQ(with.unloading->response.scaled_pressure, without.unloading->response.scaled_pressure);
  EXPECT_EQ(with.loading.response.scaled_pressure, without.loading.response.scaled_pressure);
}

TEST_F(StrainProbeTest, RejectsBadOptionsAndAnUnrelaxableReference) {
  ProbeOptions options;
  options.strain_rate = -1.0;
  EXPECT_THROW(StrainProbe(*compressed_, *scene_, options), Error);
  options.strain_rate.reset();
  options.probe_steps = 0;
  EXPECT_THROW(StrainProbe(*compressed_, *scene_, options), Error);

  PackingState shaken = probe().reference();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> jitter(0.0, 1e-6);  // m, about 1e-3 <r>
  for (Vec3& x : shaken.particles.position) x += Vec3(jitter(rng), jitter(rng), jitter(rng));
  ProbeOptions hurried;
  hurried.relax_criteria.max_steps = 10;
  try {
    StrainProbe unrelaxed(shaken, *scene_, hurried);
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--max-relax-steps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace anisogran
