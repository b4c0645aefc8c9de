// Coordination numbers and rattlers (section 2.1) on hand-made contact graphs.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "measures/coordination.hpp"

namespace anisogran {
namespace {

// Contacts between the listed pairs; geometry is irrelevant to coordination.
ContactList pairs_to_contacts(const std::vector<std::pair<int, int>>& pairs) {
  ContactList contacts;
  for (const auto& [i, j] : pairs) contacts.push_back({i, j, Vec3::UnitX(), 1e-6, 1.0});
  return contacts;
}

// Particle p (named A..H below) with 0,1,2,3,4,5,2,1 contacts, plus a clique of five particles
// (8..12) with 4 contacts each.
//   A0 isolated; F5-B1, F5-C2, F5-D3, F5-E4, F5-G; E4-C2, E4-D3, E4-H; D3-G.
ContactList mixed_graph() {
  std::vector<std::pair<int, int>> pairs = {{5, 1}, {5, 2}, {5, 3}, {5, 4}, {5, 6},
                                            {4, 2}, {4, 3}, {4, 7}, {3, 6}};
  for (int a = 8; a < 13; ++a)
    for (int b = a + 1; b < 13; ++b) pairs.push_back({a, b});
  return pairs_to_contacts(pairs);
}

TEST(Coordination, CountsPerParticle) {
  const std::vector<std::int32_t> counts = contacts_per_particle(13, mixed_graph());
  const std::vector<std::int32_t> expected = {0, 1, 2, 3, 4, 5, 2, 1, 4, 4, 4, 4, 4};
  EXPECT_EQ(counts, expected);
}

TEST(Coordination, RattlersOfHandMadeGraph) {
  const Coordination c = coordination(contacts_per_particle(13, mixed_graph()));
  EXPECT_EQ(c.particles, 13);
  EXPECT_EQ(c.contacts, 38);          // 19 pairs at both ends
  EXPECT_EQ(c.contacts_of_one, 2);    // B, H
  EXPECT_EQ(c.contacts_of_two, 4);    // C, G
  EXPECT_EQ(c.contacts_of_three, 3);  // D
  EXPECT_EQ(c.non_rattlers, 7);       // E, F and the clique
  EXPECT_EQ(c.contacts_of_non_rattlers, 29);
  EXPECT_EQ(c.reduced_contacts, 38 - 2 * 9);
  EXPECT_DOUBLE_EQ(c.coordination_number, 38.0 / 13.0);
  EXPECT_DOUBLE_EQ(c.corrected_coordination_number, 29.0 / 7.0);
  EXPECT_DOUBLE_EQ(c.reduced_coordination_number, 20.0 / 7.0);
  EXPECT_DOUBLE_EQ(c.rattler_fraction, 6.0 / 13.0);
  // With contacts on rattlers, C* (1 - phi_r) = M4/N = C - (M1 + M2 + M3)/N, not C.
  EXPECT_DOUBLE_EQ(c.corrected_coordination_number * (1.0 - c.rattler_fraction), 29.0 / 13.0);
  EXPECT_NEAR(c.corrected_coordination_number * (1.0 - c.rattler_fraction),
              c.coordination_number - 9.0 / 13.0, 1e-15);
}

TEST(Coordination, PaperIdentityHoldsWhenRattlersHaveNoContacts) {
  std::vector<std::pair<int, int>> clique;
  for (int a = 0; a < 5; ++a)
    for (int b = a + 1; b < 5; ++b) clique.push_back({a, b});
  const Coordination c = coordination(contacts_per_particle(8, pairs_to_contacts(clique)));
  EXPECT_DOUBLE_EQ(c.coordination_number, 20.0 / 8.0);
  EXPECT_DOUBLE_EQ(c.corrected_coordination_number, 4.0);
  EXPECT_DOUBLE_EQ(c.reduced_coordination_number, 4.0);
  EXPECT_DOUBLE_EQ(c.rattler_fraction, 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(c.corrected_coordination_number * (1.0 - c.rattler_fraction),
                   c.coordination_number);
}

TEST(Coordination, NoJammedParticleGivesZeroCorrectedNumbers) {
  const Coordination c =
      coordination(contacts_per_particle(3, pairs_to_contacts({{0, 1}, {1, 2}})));
  EXPECT_EQ(c.non_rattlers, 0);
  EXPECT_DOUBLE_EQ(c.coordination_number, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.corrected_coordination_number, 0.0);
  EXPECT_DOUBLE_EQ(c.reduced_coordination_number, 0.0);
  EXPECT_DOUBLE_EQ(c.rattler_fraction, 1.0);
}

TEST(Coordination, BadContactsAreErrors) {
  EXPECT_THROW(contacts_per_particle(3, pairs_to_contacts({{0, 3}})), Error);
  EXPECT_THROW(contacts_per_particle(3, pairs_to_contacts({{-1, 2}})), Error);
  EXPECT_THROW(contacts_per_particle(3, pairs_to_contacts({{1, 1}})), Error);
  EXPECT_THROW(coordination({}), Error);
  EXPECT_THROW(coordination({4, -1}), Error);
}

}  // namespace
}  // namespace anisogran
