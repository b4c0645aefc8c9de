// Stress (section 2.2), fabric Eqs. (fabriceq), (scaledFabricdefn), (fabricrelation), (Fveqn)
// against closed forms: two spheres, simple cubic and FCC lattices, and exact identities on
// random configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "lib/measures/packings.hpp"
#include "measures/coordination.hpp"
#include "measures/fabric.hpp"
#include "measures/packing.hpp"
#include "measures/stress.hpp"

namespace anisogran {
namespace {

using testing::brute_force_contacts;
using testing::make_state;

const LinearSpringDashpot kLaw{1e8, 1.0};  // the paper's k [kg/s^2], gamma [kg/s]

Mat3 e_x_e_x() { return Vec3(1, 0, 0).asDiagonal(); }

void expect_matrix_near(const Mat3& actual, const Mat3& expected, double tolerance) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(actual(r, c), expected(r, c), tolerance) << "component (" << r << "," << c << ")";
}

// Spheres of radii 1 mm and 0.5 mm overlapping by 10 um along x, i on the +x side of j.
struct TwoSpheres {
  static constexpr double radius_i = 1e-3, radius_j = 0.5e-3, overlap = 1e-5, side = 10e-3;
  static constexpr double distance = radius_i + radius_j - overlap;
  static double volume() { return side * side * side; }
};

void expect_two_sphere_closed_forms(const PackingState& state) {
  using S = TwoSpheres;
  const ContactList contacts = brute_force_contacts(state, kLaw);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].overlap, S::overlap, 1e-15);
  EXPECT_NEAR(contacts[0].branch.x(), S::distance, 1e-15);
  // sigma = (1/V) (r_i + r_j - delta) k delta e_x e_x
  expect_matrix_near(contact_stress(contacts, S::volume()),
                     S::distance * kLaw.stiffness * S::overlap / S::volume() * e_x_e_x(), 1e-3);
  // F = (1/V) (V_i + V_j) e_x e_x
  const double solid =
      4.0 / 3.0 * std::numbers::pi * (std::pow(S::radius_i, 3) + std::pow(S::radius_j, 3));
  expect_matrix_near(fabric_tensor(state.particles, contacts, S::volume()),
                     solid / S::volume() * e_x_e_x(), 1e-14);
  expect_matrix_near(orientation_fabric(contacts), e_x_e_x(), 1e-15);
}

TEST(StressFabric, TwoTouchingSpheres) {
  using S = TwoSpheres;
  const Vec3 centre = Vec3::Constant(S::side / 2);
  expect_two_sphere_closed_forms(make_state(Vec3::Constant(S::side),
                                            {centre, centre - Vec3(S::distance, 0, 0)},
                                            {S::radius_i, S::radius_j}));
}

TEST(StressFabric, TwoTouchingSpheresAcrossPeriodicFace) {
  using S = TwoSpheres;
  const Vec3 near_face(0.2e-3, 4e-3, 6e-3);  // i just inside x = 0, j just inside x = L
  expect_two_sphere_closed_forms(make_state(Vec3::Constant(S::side),
                                            {near_face, near_face - Vec3(S::distance, 0, 0)},
                                            {S::radius_i, S::radius_j}));
}

TEST(StressFabric, DashpotForceOfApproachingSpheresEntersStress) {
  using S = TwoSpheres;
  const Vec3 centre = Vec3::Constant(S::side / 2);
  PackingState state =
      make_state(Vec3::Constant(S::side), {centre, centre - Vec3(S::distance, 0, 0)},
                 {S::radius_i, S::radius_j});
  const double approach_speed = 0.01;  // m/s, i moves towards j
  state.particles.velocity[0] = Vec3(-approach_speed, 0, 0);
  const ContactList contacts = brute_force_contacts(state, kLaw);
  ASSERT_EQ(contacts.size(), 1u);
  const double force = kLaw.stiffness * S::overlap + kLaw.damping * approach_speed;
  EXPECT_NEAR(contact_stress(contacts, S::volume())(0, 0), S::distance * force / S::volume(), 1e-3);
}

TEST(StressFabric, CompressedSimpleCubicLattice) {
  const double radius = 1e-3, overlap = 2e-6, spacing = 2 * radius - overlap;
  const int cells = 4;
  const PackingState state = testing::simple_cubic(cells, radius, overlap);
  const ContactList contacts = brute_force_contacts(state, kLaw);
  const auto n = static_cast<double>(state.particles.size());
  ASSERT_EQ(contacts.size(), 3 * state.particles.size());
  const Coordination c = coordination(contacts_per_particle(state.particles.size(), contacts));
  EXPECT_DOUBLE_EQ(c.coordination_number, 6.0);
  EXPECT_DOUBLE_EQ(c.corrected_coordination_number, 6.0);
  EXPECT_DOUBLE_EQ(c.rattler_fraction, 0.0);

  // 3N pairs of l f = a k delta, one third along each axis, V = N a^3: sigma = (k delta / a^2) I.
  const double volume = state.box.volume();
  const double pressure = kLaw.stiffness * overlap / (spacing * spacing);
  const Mat3 sigma = contact_stress(contacts, volume);
  expect_matrix_near(sigma, pressure * Mat3::Identity(), 1e-9 * pressure);
  EXPECT_EQ(sigma, sigma.transpose());

  // Each particle: sum of n n over its 6 contacts = 2 I, so F = (1/V) N V_p 2 I = 2 nu I.
  const double nu = n * sphere_volume(radius) / volume;
  EXPECT_NEAR(volume_fraction(state.particles, state.box), nu, 1e-15);
  const Mat3 fabric = fabric_tensor(state.particles, contacts, volume);
  expect_matrix_near(fabric, 2 * nu * Mat3::Identity(), 1e-14);
  expect_matrix_near(orientation_fabric(contacts), Mat3::Identity() / 3, 1e-15);
  expect_matrix_near(normalized_fabric(fabric), Mat3::Identity() / 3, 1e-15);
  // Eq. (Fveqn) for equal spheres: F_v = 6 nu = nu C, so g3 = 1.
  EXPECT_NEAR(g3_factor(fabric.trace(), nu, c.coordination_number), 1.0, 1e-14);
}

TEST(StressFabric, CompressedFaceCentredCubicLattice) {
  const double radius = 1e-3, overlap = 3e-6, distance = 2 * radius - overlap;
  const double side = std::sqrt(2.0) * distance;
  const int cells = 3;
  const PackingState state = testing::face_centred_cubic(cells, radius, overlap);
  const ContactList contacts = brute_force_contacts(state, kLaw);
  const auto n = static_cast<double>(state.particles.size());
  ASSERT_EQ(contacts.size(), 6 * state.particles.size());
  const Coordination c = coordination(contacts_per_particle(state.particles.size(), contacts));
  EXPECT_DOUBLE_EQ(c.coordination_number, 12.0);

  // P = (1/3V) sum_c |l| f = 6N d k delta / (3 N b^3/4) = 8 d k delta / b^3, isotropic.
  const double volume = state.box.volume();
  const double pressure = 8 * distance * kLaw.stiffness * overlap / std::pow(side, 3);
  expect_matrix_near(contact_stress(contacts, volume), pressure * Mat3::Identity(),
                     1e-9 * pressure);
  // Sum of n n over the 12 neighbours (1,1,0)/sqrt(2)... = 4 I: F = (1/V) N V_p 4 I.
  const Mat3 fabric = fabric_tensor(state.particles, contacts, volume);
  expect_matrix_near(fabric, n * sphere_volume(radius) * 4 / volume * Mat3::Identity(), 1e-14);
  expect_matrix_near(orientation_fabric(contacts), Mat3::Identity() / 3, 1e-15);
}

// Polydisperse spheres at random places, overlapping at random: not a packing, but every exact
// identity of the definitions must hold on it.
PackingState random_configuration(double min_radius, double max_radius, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> place(0.0, 8e-3), size(min_radius, max_radius);
  std::vector<Vec3> positions;
  std::vector<double> radii;
  for (int p = 0; p < 80; ++p) {
    positions.emplace_back(place(rng), place(rng), place(rng));
    radii.push_back(size(rng));
  }
  return make_state(Vec3::Constant(8e-3), positions, radii);
}

TEST(StressFabric, ExactIdentitiesOnRandomPolydisperseConfiguration) {
  const PackingState state = random_configuration(0.5e-3, 1.5e-3, 11);
  const ContactList contacts = brute_force_contacts(state, kLaw);
  ASSERT_GT(contacts.size(), 50u);
  const Mat3 sigma = contact_stress(contacts, state.box.volume());
  EXPECT_EQ(sigma, sigma.transpose());
  const Mat3 fabric = fabric_tensor(state.particles, contacts, state.box.volume());
  EXPECT_EQ(fabric, fabric.transpose());
  EXPECT_NEAR(orientation_fabric(contacts).trace(), 1.0, 1e-14);
  EXPECT_NEAR(normalized_fabric(fabric).trace(), 1.0, 1e-14);
  // P = (1/3V) sum_c |l| f^n.
  double sum = 0;
  for (const Contact& contact : contacts) sum += contact.branch.norm() * contact.normal_force;
  EXPECT_NEAR(sigma.trace() / 3, sum / (3 * state.box.volume()), 1e-9 * sigma.trace());
}

// Per-particle stress: each contact half and half, sigma_i = (1/(2 V_i)) sum l (x) f, so that
// sum_i V_i sigma_i = V sigma; zero for particles without contacts.
TEST(StressFabric, ParticleStressAddsUpToTheStress) {
  const PackingState state = random_configuration(0.5e-3, 1.5e-3, 11);
  const ContactList contacts = brute_force_contacts(state, kLaw);
  const std::vector<Mat3> stress = particle_stress(contacts, state.particles.radius);
  ASSERT_EQ(stress.size(), state.particles.size());
  Mat3 total = Mat3::Zero();
  for (std::size_t i = 0; i < stress.size(); ++i) {
    EXPECT_EQ(stress[i], stress[i].transpose());
    total += sphere_volume(state.particles.radius[i]) * stress[i];
  }
  const Mat3 sigma = contact_stress(contacts, state.box.volume());
  expect_matrix_near(total / state.box.volume(), sigma, 1e-12 * sigma.trace());
  const auto counts = contacts_per_particle(state.particles.size(), contacts);
  for (std::size_t i = 0; i < stress.size(); ++i)
    if (counts[i] == 0) {
      EXPECT_EQ(stress[i], Mat3::Zero());
    }

  // Two spheres: each carries half of l (x) f over its own volume.
  using S = TwoSpheres;
  const Vec3 centre = Vec3::Constant(S::side / 2);
  const PackingState pair =
      make_state(Vec3::Constant(S::side), {centre, centre - Vec3(S::distance, 0, 0)},
                 {S::radius_i, S::radius_j});
  const std::vector<Mat3> two =
      particle_stress(brute_force_contacts(pair, kLaw), pair.particles.radius);
  const double half = 0.5 * S::distance * kLaw.stiffness * S::overlap;
  expect_matrix_near(two[0], half / sphere_volume(S::radius_i) * e_x_e_x(), 1e-6 * two[0](0, 0));
  expect_matrix_near(two[1], half / sphere_volume(S::radius_j) * e_x_e_x(), 1e-6 * two[1](0, 0));
  ContactList bad = brute_force_contacts(pair, kLaw);
  bad[0].j = 5;
  EXPECT_THROW(particle_stress(bad, pair.particles.radius), Error);
}

TEST(StressFabric, FabricRelationIsExactForEqualSpheres) {
  const PackingState state = random_configuration(1e-3, 1e-3, 5);
  const ContactList contacts = brute_force_contacts(state, kLaw);
  ASSERT_GT(contacts.size(), 50u);
  const Mat3 fabric = fabric_tensor(state.particles, contacts, state.box.volume());
  expect_matrix_near(normalized_fabric(fabric), orientation_fabric(contacts), 1e-14);
  const Coordination c = coordination(contacts_per_particle(state.particles.size(), contacts));
  EXPECT_NEAR(
      g3_factor(fabric.trace(), volume_fraction(state.particles, state.box), c.coordination_number),
      1.0, 1e-13);
}

TEST(StressFabric, G3OfTwoSizesFromItsDefinition) {
  // One contact between V_i and V_j spheres: F_v = (V_i + V_j)/V, nu = (V_i + V_j)/V, C = 1.
  EXPECT_DOUBLE_EQ(g3_factor(0.3, 0.3, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(g3_factor(2.44, 0.5, 4.0), 1.22);
  EXPECT_DOUBLE_EQ(g3_factor(0.0, 0.5, 0.0), 0.0);
}

TEST(StressFabric, EmptyContactListGivesZeroTensors) {
  const PackingState state = random_configuration(1e-4, 1e-4, 3);
  EXPECT_EQ(contact_stress({}, state.box.volume()), Mat3::Zero());
  EXPECT_EQ(fabric_tensor(state.particles, {}, state.box.volume()), Mat3::Zero());
  EXPECT_EQ(orientation_fabric({}), Mat3::Zero());
  EXPECT_EQ(normalized_fabric(Mat3::Zero()), Mat3::Zero());
}

TEST(StressFabric, StiffnessScaleIsKOverMeanDiameter) {
  EXPECT_DOUBLE_EQ(stiffness_scale(kLaw, 1e-3), 5e10);  // 1e8 / 2e-3 Pa
  EXPECT_THROW(stiffness_scale(kLaw, 0.0), Error);
}

TEST(StressFabric, DegenerateInputsAreErrors) {
  const PackingState state = random_configuration(1e-3, 1e-3, 5);
  const Contact zero_branch{0, 1, Vec3::Zero(), 1e-6, 1.0};
  const Contact bad_force{0, 1, Vec3::UnitX() * 1e-3, 1e-6, std::nan("")};
  const Contact outside{0, 80, Vec3::UnitX() * 1e-3, 1e-6, 1.0};
  EXPECT_THROW(contact_stress({zero_branch}, 1.0), Error);
  EXPECT_THROW(contact_stress({bad_force}, 1.0), Error);
  EXPECT_THROW(contact_stress({}, 0.0), Error);
  EXPECT_THROW(fabric_tensor(state.particles, {outside}, 1.0), Error);
  EXPECT_THROW(fabric_tensor(state.particles, {zero_branch}, 1.0), Error);
  EXPECT_THROW(orientation_fabric({zero_branch}), Error);
}

}  // namespace
}  // namespace anisogran
