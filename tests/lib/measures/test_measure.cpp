// measure(): every quantity of a state at once, on closed-form packings, and the shared column
// layout.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <numbers>
#include <set>

#include "lib/measures/packings.hpp"
#include "measures/measure.hpp"

namespace anisogran {
namespace {

const LinearSpringDashpot kLaw{1e8, 1.0};  // the paper's k [kg/s^2], gamma [kg/s]

Scene paper_scene() {
  Scene scene;
  scene.normal = std::make_shared<LinearSpringDashpot>(kLaw);
  return scene;
}

TEST(Measure, CompressedSimpleCubicLattice) {
  const double radius = 1e-3, overlap = 2e-6, spacing = 2 * radius - overlap;
  PackingState state = testing::simple_cubic(4, radius, overlap);
  state.time = 1.5e-3;
  state.step = 42;
  state.box.strain = Vec3(-0.01, 0.01, 0.0);  // the shear path, compression positive
  const Vec3 drift(0.1, -0.2, 0.3);  // common velocity: no relative motion, no dashpot force
  for (Vec3& v : state.particles.velocity) v = drift;
  const Scene scene = paper_scene();
  const ContactList contacts = testing::brute_force_contacts(state, kLaw);
  const Measurement m = measure(state, contacts, scene);
  const double n = 64, k = kLaw.stiffness;
  const double mass = testing::kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);

  EXPECT_EQ(m.step, 42);
  EXPECT_DOUBLE_EQ(m.time, 1.5e-3);
  EXPECT_NEAR(m.deviatoric_strain, std::sqrt(2.0) * 0.01, 1e-17);
  EXPECT_DOUBLE_EQ(m.volumetric_strain, 0.0);
  EXPECT_DOUBLE_EQ(m.mean_radius, radius);
  EXPECT_NEAR(m.volume_fraction, std::numbers::pi / 6 * std::pow(2 * radius / spacing, 3), 1e-14);
  EXPECT_EQ(m.contact_pairs, 192);
  EXPECT_EQ(m.coordination.contacts, 384);
  EXPECT_DOUBLE_EQ(m.coordination.coordination_number, 6.0);
  EXPECT_DOUBLE_EQ(m.coordination.rattler_fraction, 0.0);

  const double pressure = k * overlap / (spacing * spacing);
  const double k_star = k / (2 * radius);
  EXPECT_DOUBLE_EQ(m.stiffness_scale, k_star);
  EXPECT_NEAR(m.pressure, pressure, 1e-9 * pressure);
  EXPECT_NEAR(m.scaled_pressure, pressure / k_star, 1e-9 * pressure / k_star);
  EXPECT_NEAR(m.deviatoric_stress, 0.0, 1e-9 * pressure);
  EXPECT_NEAR(m.stress_ratio, 0.0, 1e-9);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(m.stress_eigenvalues[a], pressure, 1e-9 * pressure);

  EXPECT_NEAR(m.isotropic_fabric, 6 * m.volume_fraction, 1e-14);
  EXPECT_NEAR(m.deviatoric_fabric, 0.0, 1e-14);
  EXPECT_NEAR(m.deviatoric_orientation_fabric, 0.0, 1e-15);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(m.fabric_eigenvalues[a], 2 * m.volume_fraction, 1e-14);
    EXPECT_NEAR(m.orientation_fabric_eigenvalues[a], 1.0 / 3, 1e-15);
    EXPECT_NEAR(m.normalized_fabric_eigenvalues[a], 1.0 / 3, 1e-15);
  }
  EXPECT_NEAR(m.g3, 1.0, 1e-14);

  EXPECT_NEAR(m.kinetic_energy, 0.5 * n * mass * drift.squaredNorm(), 1e-12 * m.kinetic_energy);
  EXPECT_NEAR(m.elastic_energy, 192 * 0.5 * k * overlap * overlap, 1e-9 * m.elastic_energy);
  EXPECT_NEAR(m.mean_overlap, overlap, 1e-15);
  EXPECT_NEAR(m.max_overlap, overlap, 1e-15);
  EXPECT_NEAR(m.max_relative_overlap, overlap / radius, 1e-12);
}

// One contact along `axis` between two 1 mm spheres: sigma = s e e, P = s/3,
// sigma_dev = Fsgn s sqrt(2/3), so s_dev = Fsgn sqrt(6).
double stress_ratio_of_contact_along(int axis) {
  const double radius = 1e-3, overlap = 1e-6;
  const Vec3 centre = Vec3::Constant(5e-3);
  const Vec3 offset = (2 * radius - overlap) * Vec3::Unit(axis);
  const PackingState state =
      testing::make_state(Vec3::Constant(10e-3), {centre, centre - offset}, {radius, radius});
  const Scene scene = paper_scene();
  return measure(state, testing::brute_force_contacts(state, kLaw), scene).stress_ratio;
}

TEST(Measure, StressRatioSignFollowsTheShearReference) {
  EXPECT_NEAR(stress_ratio_of_contact_along(1), std::sqrt(6.0), 1e-12);   // y: compressed axis
  EXPECT_NEAR(stress_ratio_of_contact_along(0), -std::sqrt(6.0), 1e-12);  // x: expanding axis
}

TEST(Measure, LoosePackingHasZeroRatiosNotNaN) {
  const PackingState state =
      testing::make_state(Vec3::Constant(10e-3), {Vec3::Constant(2e-3)}, {1e-3});
  const Measurement m = measure(state, {}, paper_scene());
  EXPECT_EQ(m.stress_ratio, 0.0);
  EXPECT_EQ(m.g3, 0.0);
  EXPECT_EQ(m.coordination.corrected_coordination_number, 0.0);
  EXPECT_EQ(m.normalized_fabric_eigenvalues, Vec3::Zero());
}

TEST(Measure, InconsistentStatesAreErrors) {
  PackingState state = testing::simple_cubic(3, 1e-3, 1e-6);
  const Scene scene = paper_scene();
  const ContactList contacts = testing::brute_force_contacts(state, kLaw);

  PackingState nan_velocity = state;
  nan_velocity.particles.velocity[3].x() = std::nan("");
  EXPECT_THROW(measure(nan_velocity, contacts, scene), Error);

  PackingState missing_masses = state;
  missing_masses.particles.mass.pop_back();
  EXPECT_THROW(measure(missing_masses, contacts, scene), Error);

  ContactList outside = contacts;
  outside.back().j = 27;
  EXPECT_THROW(measure(state, outside, scene), Error);

  PackingState empty;
  EXPECT_THROW(measure(empty, {}, scene), Error);
}

TEST(Measure, ColumnsAreUniqueSnakeCaseAndMatchTheRow) {
  const auto columns = measurement_columns();
  std::set<std::string> names;
  for (const Column& c : columns) {
    const std::string name = c.name, unit = c.unit;
    EXPECT_TRUE(names.insert(name).second) << "duplicate column " << name;
    EXPECT_FALSE(unit.empty()) << name;
    for (const char ch : name)
      EXPECT_TRUE(std::islower(static_cast<unsigned char>(ch)) ||
                  std::isdigit(static_cast<unsigned char>(ch)) || ch == '_')
          << name;
  }
  for (const Column& required : {column::time,
                                 column::step,
                                 column::volume_fraction,
                                 column::scaled_pressure,
                                 column::scaled_deviatoric_stress,
                                 column::stress_ratio,
                                 column::isotropic_fabric,
                                 column::deviatoric_fabric,
                                 column::coordination_number,
                                 column::corrected_coordination_number,
                                 column::reduced_coordination_number,
                                 column::rattler_fraction,
                                 column::fabric_xx,
                                 column::fabric_yy,
                                 column::fabric_zz,
                                 column::orientation_fabric_xx,
                                 column::fabric_eigenvalue_1,
                                 column::orientation_fabric_eigenvalue_3,
                                 column::g3,
                                 column::kinetic_energy,
                                 column::elastic_energy,
                                 column::mean_overlap,
                                 column::max_overlap,
                                 column::deviatoric_strain,
                                 column::volumetric_strain})
    EXPECT_TRUE(names.count(required)) << required;

  Measurement m;
  m.scaled_pressure = 0.25;
  m.fabric(1, 1) = 0.75;
  m.coordination.rattler_fraction = 0.125;
  const std::vector<double> row = measurement_row(m);
  ASSERT_EQ(row.size(), columns.size());
  const auto value_of = [&](const std::string& name) {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return row[c];
    return std::nan("");
  };
  EXPECT_EQ(value_of(column::scaled_pressure), 0.25);
  EXPECT_EQ(value_of(column::fabric_yy), 0.75);
  EXPECT_EQ(value_of(column::rattler_fraction), 0.125);
}

TEST(Measure, TextReportHasOneAlignedLinePerColumn) {
  Measurement m;
  m.scaled_pressure = 0.25;
  const std::string text = format_measurement(m);
  EXPECT_NE(text.find(std::string(column::scaled_pressure) + " "), std::string::npos);
  EXPECT_NE(text.find("= 0.25 [1]\n"), std::string::npos);
  EXPECT_NE(text.find("= 0 [Pa]\n"), std::string::npos);
  std::size_t lines = 0, equals_column = std::string::npos;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    const std::size_t equals = text.find(" = ", start);
    if (equals_column == std::string::npos) equals_column = equals - start;
    EXPECT_EQ(equals - start, equals_column);
    ++lines;
    start = end + 1;
  }
  EXPECT_EQ(lines, measurement_columns().size());
}

}  // namespace
}  // namespace anisogran
