// Speed of measure() on a paper-sized state: 9261 = 21^3 spheres on a slightly compressed,
// slightly disordered simple cubic lattice, every lattice bond a contact (27783 contacts, 6 per
// particle), listed in random order as a neighbour search might produce them.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <numbers>
#include <random>

#include "measures/measure.hpp"

namespace {

using anisogran::Contact;
using anisogran::ContactList;
using anisogran::PackingState;
using anisogran::Vec3;

struct Workload {
  PackingState state;
  ContactList contacts;
  anisogran::Scene scene;
};

Workload paper_sized_lattice() {
  constexpr int cells = 21;
  constexpr double mean_radius = 1e-3, spacing = 2 * mean_radius * (1 - 1e-3);
  std::mt19937_64 rng(2014);
  std::uniform_real_distribution<double> radius_jitter(-2e-7, 2e-7), velocity(-1e-3, 1e-3);
  Workload w;
  w.state.box.lengths = Vec3::Constant(cells * spacing);
  auto& p = w.state.particles;
  p.resize(cells * cells * cells);
  const auto index = [](int x, int y, int z) {
    return ((x + cells) % cells * cells + (y + cells) % cells) * cells + (z + cells) % cells;
  };
  for (int x = 0; x < cells; ++x)
    for (int y = 0; y < cells; ++y)
      for (int z = 0; z < cells; ++z) {
        const auto i = static_cast<std::size_t>(index(x, y, z));
        p.id[i] = static_cast<std::int64_t>(i);
        p.radius[i] = mean_radius + radius_jitter(rng);
        p.mass[i] = 2000.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
        p.position[i] = spacing * Vec3(x + 0.5, y + 0.5, z + 0.5);
        p.velocity[i] = Vec3(velocity(rng), velocity(rng), velocity(rng));
      }
  for (int x = 0; x < cells; ++x)
    for (int y = 0; y < cells; ++y)
      for (int z = 0; z < cells; ++z)
        for (int axis = 0; axis < 3; ++axis) {  // the bond to the -x, -y or -z neighbour
          const int i = index(x, y, z);
          const int j = index(x - (axis == 0), y - (axis == 1), z - (axis == 2));
          const auto pi = static_cast<std::size_t>(i), pj = static_cast<std::size_t>(j);
          const Vec3 branch = w.state.box.minimum_image(p.position[pi] - p.position[pj]);
          const double overlap = p.radius[pi] + p.radius[pj] - branch.norm();
          w.contacts.push_back(
              {i, j, branch, overlap,
               w.scene.normal->elastic_force(
                   overlap, anisogran::effective_radius(p.radius[pi], p.radius[pj]))});
        }
  std::shuffle(w.contacts.begin(), w.contacts.end(), rng);
  return w;
}

void BM_measure_paper_sized_lattice(benchmark::State& bench) {
  const Workload w = paper_sized_lattice();
  for (auto _ : bench) benchmark::DoNotOptimize(anisogran::measure(w.state, w.contacts, w.scene));
  bench.counters["particles"] = static_cast<double>(w.state.particles.size());
  bench.counters["contacts"] = static_cast<double>(w.contacts.size());
}
BENCHMARK(BM_measure_paper_sized_lattice)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
