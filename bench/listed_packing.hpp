// bench_engine's dense paper packing (N = 9261, nu = 0.70) in cell order with its neighbour list
// at the default skin, as at a step of a run: the fixed input of the benchmarks that time one
// pass over the list (bench_roofline, bench_cluster_pair).
#pragma once

#include <benchmark/benchmark.h>

#include "dense_packing.hpp"
#include "engine/force_loop.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particle_arrays.hpp"
#include "measures/packing.hpp"

namespace anisogran::paper_bench {

struct ListedPacking {
  ParticleArrays particles;
  NeighborList list;
  ForceInput input;

  explicit ListedPacking(const PackingState& state)
      : particles(ParticleArrays::from(state.particles)),
        list(SimulationOptions{}.skin() * mean_radius(state.particles)),
        input{list, NeighborList::image_shifts(state.box.lengths),
              Vec3(-0.5 * kShearRate, 0.5 * kShearRate, 0.0)} {
    list.build(particles, state.box.lengths, /*reorder=*/true);
  }
};

inline const PackingState& dense_paper_packing() {
  static const PackingState state = dense_packing(21);
  return state;
}

// One per process; the passes write forces, which nothing else reads.
inline ListedPacking& listed_packing() {
  static ListedPacking listed(dense_paper_packing());
  return listed;
}

// The benchmark's time per listed pair, ns_per_listed_pair (the inverted rate of pairs
// evaluated: seconds per 1e9 pairs).
inline void per_pair_counters(benchmark::State& bench, const NeighborList& list) {
  bench.counters["ns_per_listed_pair"] = benchmark::Counter(
      1e-9 * static_cast<double>(list.pair_count()) * static_cast<double>(bench.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace anisogran::paper_bench
