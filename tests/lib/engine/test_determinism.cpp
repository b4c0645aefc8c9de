// Same input, same result, bit for bit: on repeated runs and on 1 or 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "support/shared_state.hpp"

namespace anisogran::testing {
namespace {

// 600 particles: above the size where the engine's loops go parallel.
const PackingState& dense() {
  static const PackingState state =
      *shared_state("determinism_dense", [] { return dense_packing(600, 3.0, 0.70, 21, 3000); });
  return state;
}

PackingState shear(int threads) {
  omp_set_num_threads(threads);
  Simulation simulation(dense(), paper_scene());
  const double duration = 1500 * simulation.time_step();
  simulation.set_strain_path(StrainPath::undrained_shear(50.0, duration));
  simulation.advance_path();
  omp_set_num_threads(omp_get_num_procs());
  return simulation.state();
}

bool bit_identical(const PackingState& a, const PackingState& b) {
  const auto same = [](const std::vector<Vec3>& x, const std::vector<Vec3>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(Vec3)) == 0;
  };
  return same(a.particles.position, b.particles.position) &&
         same(a.particles.velocity, b.particles.velocity) && a.particles.id == b.particles.id &&
         a.box.lengths == b.box.lengths;
}

TEST(Determinism, RepeatedRunsOnTwoThreadsAreBitIdentical) {
  ASSERT_GT(dense().particles.size(), 512u);
  const PackingState first = shear(2), second = shear(2);
  EXPECT_TRUE(bit_identical(first, second));
  EXPECT_FALSE(bit_identical(first, dense()));  // it did move
}

TEST(Determinism, OneAndTwoThreadsAreBitIdentical) {
  EXPECT_TRUE(bit_identical(shear(1), shear(2)));
}

}  // namespace
}  // namespace anisogran::testing
