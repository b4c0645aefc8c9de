// The cluster-pair layout of pass 1 (docs/engine.md "Cluster pairs"; docs/performance.md "The
// cluster-pair layout, measured") against the list, on bench_engine's dense paper packing
// (N = 9261, nu = 0.70), one thread, everything in cache:
//   BM_ScalarNormalForces  the normal forces as the list layout computes them: the pair pass
//                          (PairPassOf<LinearSpringDashpot>) and the body pass of no effect
//                          (each particle's reactions summed from the per-pair forces)
//   BM_ClusterNormalForces the same forces from the cluster layout (ClusterPassOf, AVX-512),
//                          with the entries per listed pair and the share of the lanes that list
//                          a pair; checked against the list's on every run (it fails beyond the
//                          overlaps' round-off), so both time the same physics
//   BM_ClusterPairsBuild   the layout made from the list, as at every list build (bench_engine's
//                          BM_NeighborListBuild times the list's own build)
// The variants tried before the layout was built in (clusters of 8, two entries per 512-bit
// register, Morton-ordered clusters) were measured by this file at commit d7d57cd.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/force_passes.hpp"
#include "listed_packing.hpp"
#include "scene/laws/linear_spring_dashpot.hpp"

namespace anisogran {
namespace {

using paper_bench::ListedPacking;
using paper_bench::per_pair_counters;

const LinearSpringDashpot& paper_law() {
  static const LinearSpringDashpot law(1e8, 1.0);  // the paper scene's k (kg/s^2), gamma (kg/s)
  return law;
}

// The body pass of no body effect: pass 2 alone, each particle's reactions subtracted.
const force_passes::BodyPassOf<>& reactions_only() {
  static const force_passes::BodyPassOf<> pass{Scene{}};
  return pass;
}

// particles.force = the normal forces on both particles of every listed pair, the list's way.
void scalar_normal_forces(ListedPacking& packing, std::vector<double>& pair_force) {
  static const force_passes::PairPassOf<LinearSpringDashpot> pass(paper_law());
  ParticleArrays& particles = packing.particles;
  pass.compute(packing.input, particles.velocity, particles, pair_force);
  reactions_only().compute(packing.input, particles.velocity, particles, pair_force);
}

// The same from the cluster layout: its own forces, then the reaction sums subtracted.
void cluster_normal_forces(ListedPacking& packing, ClusterScratch& scratch) {
  static const force_passes::ClusterPassOf<LinearSpringDashpot> pass(paper_law());
  ParticleArrays& particles = packing.particles;
  pass.compute(packing.input, particles.velocity, particles, scratch);
  reactions_only().apply(packing.input, particles.velocity, particles, scratch);
}

void BM_ScalarNormalForces(benchmark::State& bench) {
  omp_set_num_threads(1);
  ListedPacking& packing = paper_bench::listed_packing();
  std::vector<double> pair_force;
  for (auto _ : bench) {
    scalar_normal_forces(packing, pair_force);
    benchmark::ClobberMemory();
  }
  per_pair_counters(bench, packing.list);
}

void BM_ClusterNormalForces(benchmark::State& bench) {
  if (!cluster_kernel_supported()) {
    bench.SkipWithError("skipped: the cluster kernel needs AVX-512 (F, DQ, VL), absent here");
    return;
  }
  omp_set_num_threads(1);
  ListedPacking& packing = paper_bench::listed_packing();
  std::vector<double> pair_force;
  scalar_normal_forces(packing, pair_force);
  const std::vector<double> on_list = packing.particles.force;
  ClusterScratch scratch;
  cluster_normal_forces(packing, scratch);
  double largest = 0.0, difference = 0.0;
  for (std::size_t k = 0; k < on_list.size(); ++k) {
    largest = std::max(largest, std::abs(on_list[k]));
    difference = std::max(difference, std::abs(packing.particles.force[k] - on_list[k]));
  }
  if (!(difference <= 1e-9 * largest)) {
    bench.SkipWithError(("the cluster forces differ from the list's by " +
                         std::to_string(difference / largest) + " of the largest")
                            .c_str());
    return;
  }
  for (auto _ : bench) {
    cluster_normal_forces(packing, scratch);
    benchmark::ClobberMemory();
  }
  per_pair_counters(bench, packing.list);
  const double entries = static_cast<double>(scratch.layout.partner().size());
  const double listed = static_cast<double>(packing.list.pair_count());
  bench.counters["entries_per_listed_pair"] = entries / listed;
  bench.counters["listed_lane_share"] = listed / (ClusterPairs::kWidth * entries);
  bench.counters["largest_force_difference"] = difference / largest;
  bench.counters["colours"] = static_cast<double>(scratch.layout.colour_count());
}

void BM_ClusterPairsBuild(benchmark::State& bench) {
  omp_set_num_threads(static_cast<int>(bench.range(0)));
  const ListedPacking& packing = paper_bench::listed_packing();
  ClusterPairs layout;
  for (auto _ : bench) {
    layout.build(packing.list, packing.particles.size());
    benchmark::DoNotOptimize(layout.partner().data());
  }
}

BENCHMARK(BM_ScalarNormalForces)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_ClusterNormalForces)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_ClusterPairsBuild)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace anisogran

BENCHMARK_MAIN();
