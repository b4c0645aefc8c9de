// The cell + Verlet list finds exactly the touching pairs a brute-force search finds, for
// polydispersity w = 1, 3, 10, before and after the box is sheared to aspect ratio 4 while
// the particles cross the periodic faces many times.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "brute_force.hpp"
#include "engine/contacts.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"

namespace anisogran::testing {
namespace {

void expect_same_contacts(const ContactList& found, const PackingState& state, double w) {
  const auto expected = brute_force_overlaps(state);
  ASSERT_GT(expected.size(), 50u) << "too few contacts to prove anything";
  ASSERT_EQ(found.size(), expected.size()) << "w = " << w;
  for (const Contact& contact : found) {
    const auto it = expected.find({contact.i, contact.j});
    ASSERT_NE(it, expected.end()) << "pair " << contact.i << ", " << contact.j << " w = " << w;
    EXPECT_NEAR(contact.overlap, it->second, 1e-15);
    EXPECT_NEAR(contact.branch.norm(),
                state.particles.radius[static_cast<std::size_t>(contact.i)] +
                    state.particles.radius[static_cast<std::size_t>(contact.j)] - it->second,
                1e-15);
  }
}

// The list holds every pair within r_i + r_j + skin, once, and no other.
void expect_exact_list(const PackingState& state, double skin) {
  ParticleArrays particles = ParticleArrays::from(state.particles);
  NeighborList list(skin);
  list.build(particles, state.box.lengths, /*reorder=*/true);
  std::set<std::pair<std::int64_t, std::int64_t>> listed;  // by id
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k) {
      const std::int64_t a = particles.id[i];
      const std::int64_t b = particles.id[static_cast<std::size_t>(list.partner()[k])];
      EXPECT_TRUE(listed.insert({std::min(a, b), std::max(a, b)}).second) << "pair listed twice";
    }
  std::size_t expected = 0;
  const auto& p = state.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (state.box.minimum_image(p.position[i] - p.position[j]).norm() <
          p.radius[i] + p.radius[j] + skin) {
        ++expected;
        EXPECT_TRUE(listed.count({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])}));
      }
  EXPECT_EQ(listed.size(), expected);
}

class NeighborSearch : public ::testing::TestWithParam<double> {};

TEST_P(NeighborSearch, ListHoldsExactlyThePairsWithinTheSkin) {
  expect_exact_list(random_packing(400, GetParam(), 0.2, 11, /*separated=*/false), 0.3e-3);
}

// Dense and large enough for at least three cells per axis (the half stencil, whose cells out
// of a particle's reach are skipped), with a hundred particles on a cell face along each axis:
// a skipped cell must never hold a partner.
TEST_P(NeighborSearch, DenseListHoldsExactlyThePairsWithinTheSkin) {
  const double w = GetParam();
  PackingState state = random_packing(3000, w, 0.6, 14, /*separated=*/false);
  const double skin = 0.15e-3;
  const auto& radius = state.particles.radius;
  const double range = 2.0 * *std::max_element(radius.begin(), radius.end()) + skin;
  for (int a = 0; a < 3; ++a) {
    const int cells = static_cast<int>(state.box.lengths[a] / range);  // as the list cuts them
    ASSERT_GE(cells, 3) << "w = " << w << ": the full stencil, nothing skipped";
    for (std::size_t i = 0; i < 300; ++i)  // every third particle on a face along a
      if ((i + static_cast<std::size_t>(a)) % 3 == 0)
        state.particles.position[i][a] =
            state.box.lengths[a] * static_cast<double>(i % static_cast<std::size_t>(cells)) / cells;
  }
  expect_exact_list(state, skin);
}

TEST_P(NeighborSearch, ContactsMatchBruteForceBeforeAndAfterLargeShear) {
  const double w = GetParam();
  PackingState state = random_packing(400, w, 0.2, 12, /*separated=*/false);
  randomise_velocities(state, 20.0, 13);  // m/s: many face crossings during the run
  expect_same_contacts(find_contacts(state, paper_scene()), state, w);

  // Nearly force-free particles (tiny k), so they fly ballistically through each other.
  Scene scene = paper_scene(/*contact_damping=*/false, /*background=*/false);
  scene.normal = std::make_shared<LinearSpringDashpot>(1e-9, 0.0);
  SimulationOptions options;
  options.time_step = 1e-6;
  options.relative_overlap_limit = std::numeric_limits<double>::infinity();
  Simulation simulation(state, scene, options);
  expect_same_contacts(simulation.contacts(), simulation.state(), w);
  // Undrained shear to aspect ratio L_x / L_y = exp(2 eps) = 4.
  const std::int64_t steps = 10000;
  const double duration = static_cast<double>(steps) * options.time_step.value();
  simulation.set_strain_path(StrainPath::undrained_shear(std::log(2.0) / duration, duration));
  for (int chunk = 0; chunk < 4; ++chunk) {
    simulation.advance(steps / 4);
    expect_same_contacts(simulation.contacts(), simulation.state(), w);
  }
  const PeriodicBox& box = simulation.box();
  EXPECT_NEAR(box.lengths[0] / box.lengths[1], 4.0, 1e-12);
  // Each particle travelled ~ 20 sqrt(3) m/s x 10 ms = 0.35 m, many box lengths.
  EXPECT_GT(20.0 * duration / box.lengths.maxCoeff(), 4.0);
  EXPECT_GT(simulation.neighbor_list_builds(), 100);
}

INSTANTIATE_TEST_SUITE_P(Polydispersity, NeighborSearch, ::testing::Values(1.0, 3.0, 10.0));

TEST(NeighborSearchErrors, BoxSmallerThanTwiceTheRangeIsRefused) {
  PackingState state;
  state.box.lengths = Vec3(10e-3, 10e-3, 4e-3);
  add_particle(state, 1e-3, Vec3(2e-3, 2e-3, 2e-3));
  add_particle(state, 1e-3, Vec3(6e-3, 6e-3, 2e-3));
  EXPECT_THROW(Simulation(state, paper_scene()), Error);
}

}  // namespace
}  // namespace anisogran::testing
