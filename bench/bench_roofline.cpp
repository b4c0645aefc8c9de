// Where the pair pass's limit is (docs/performance.md, "Where the limit is"): the machine's
// ceilings measured next to the pass itself, on the dense paper packing of bench_engine
// (N = 9261, nu = 0.70, one thread).
//   BM_PairPass           the pair pass of the linear law (PairPassOf<LinearSpringDashpot>):
//                         ns per listed pair, and the share of listed pairs that touch
//   BM_PairOperandFetch   the same walk over the same list loading every operand the pass
//                         loads (x_j, v_j, r_j, the image shift, the list) and storing the
//                         per-pair force slot, with no arithmetic but a sum: the fetch alone
//   BM_StreamTriad/KiB    a[k] = b[k] + s c[k] over three arrays of KiB each: the bandwidth of
//                         the level the size lands in (bytes_per_s counts 24 B per element)
//   BM_ScalarPeak         independent scalar multiply-add chains (as the pass's scalar code
//                         compiles, -ffp-contract=off: a multiply and an add): flops per second
//   BM_ScalarSqrtDivide   1 / sqrt(d2) of independent values, as a touching pair takes it:
//                         ns per square root and division
// The roofline is then the largest of (bytes per pair / bandwidth) and (flops per pair / peak)
// against the measured time per pair.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "engine/force_passes.hpp"
#include "listed_packing.hpp"
#include "scene/laws/linear_spring_dashpot.hpp"

namespace anisogran {
namespace {

using paper_bench::ListedPacking;
using paper_bench::per_pair_counters;
ListedPacking& packing() { return paper_bench::listed_packing(); }

void BM_PairPass(benchmark::State& bench) {
  omp_set_num_threads(1);
  ListedPacking& local = packing();
  const LinearSpringDashpot law(1e8, 1.0);
  const force_passes::PairPassOf<LinearSpringDashpot> pass(law);
  std::vector<double> pair_force;
  for (auto _ : bench) {
    pass.compute(local.input, local.particles.velocity, local.particles, pair_force);
    benchmark::ClobberMemory();
  }
  per_pair_counters(bench, local.list);
  bench.counters["touching_share"] =
      static_cast<double>(pass.contacts(local.input, local.particles).size()) /
      static_cast<double>(local.list.pair_count());
  bench.counters["pairs_per_particle"] =
      static_cast<double>(local.list.pair_count()) / static_cast<double>(local.particles.size());
}

void BM_PairOperandFetch(benchmark::State& bench) {
  const ListedPacking& p = packing();
  const std::int32_t* first = p.list.first().data();
  const std::int32_t* partner = p.list.partner().data();
  const std::uint8_t* image = p.list.image().data();
  const double* x = p.particles.position.data();
  const double* v = p.particles.velocity.data();
  const double* radius = p.particles.radius.data();
  const double* shift = p.input.image_shift.data();
  std::vector<double> pair_force(3 * p.list.pair_count());
  const std::size_t n = p.particles.size();
  for (auto _ : bench) {
    for (std::size_t i = 0; i < n; ++i) {
      double sum = x[3 * i] + v[3 * i] + radius[i];
      for (std::int32_t k = first[i]; k < first[i + 1]; ++k) {
        const std::size_t j = static_cast<std::size_t>(partner[k]);
        const double* s = shift + 3 * image[k];
        double operands = radius[j] + s[0] + s[1] + s[2];
        for (int a = 0; a < 3; ++a) operands += x[3 * j + a] + v[3 * j + a];
        for (int a = 0; a < 3; ++a) pair_force[3 * static_cast<std::size_t>(k) + a] = operands;
        sum += operands;
      }
      benchmark::DoNotOptimize(sum);
    }
    benchmark::ClobberMemory();
  }
  per_pair_counters(bench, p.list);
}

void BM_StreamTriad(benchmark::State& bench) {
  const std::size_t elements = static_cast<std::size_t>(bench.range(0)) * 1024 / 8;
  std::vector<double> a(elements, 0.0), b(elements, 1.0), c(elements, 2.0);
  const double s = 0.5;
  for (auto _ : bench) {
    for (std::size_t k = 0; k < elements; ++k) a[k] = b[k] + s * c[k];
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(a.data());
  bench.counters["bytes_per_s"] = benchmark::Counter(
      24.0 * static_cast<double>(elements) * static_cast<double>(bench.iterations()),
      benchmark::Counter::kIsRate, benchmark::Counter::kIs1024);
}

// Twelve independent chains, so that the latency of a multiply and its add (about six cycles)
// is hidden behind the others and the floating-point pipes stay full; not vectorised, like the
// pair kernel, whose operands are gathered one pair at a time.
__attribute__((optimize("no-tree-vectorize"))) void BM_ScalarPeak(benchmark::State& bench) {
  double chain[12] = {1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1};
  const double scale = 0.999999, offset = 1e-7;
  constexpr int kRounds = 4096;
  for (auto _ : bench) {
    for (int round = 0; round < kRounds; ++round)
      for (double& value : chain) value = value * scale + offset;
    benchmark::DoNotOptimize(chain);
  }
  bench.counters["flops_per_s"] = benchmark::Counter(
      2.0 * 12.0 * kRounds * static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

__attribute__((optimize("no-tree-vectorize"))) void BM_ScalarSqrtDivide(benchmark::State& bench) {
  std::vector<double> squared(4096);  // in L1
  for (std::size_t k = 0; k < squared.size(); ++k)
    squared[k] = 1e-6 * (1.0 + 1e-3 * static_cast<double>(k));
  for (auto _ : bench) {
    double sum = 0;
    for (const double value : squared) sum += 1.0 / std::sqrt(value);
    benchmark::DoNotOptimize(sum);
  }
  bench.counters["ns_per_sqrt_and_divide"] = benchmark::Counter(
      1e-9 * static_cast<double>(squared.size()) * static_cast<double>(bench.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_PairPass)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_PairOperandFetch)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);
// 16 KiB per array: L1; 256 KiB: L2; 4 MiB: L3; 256 MiB: memory.
BENCHMARK(BM_StreamTriad)->Arg(16)->Arg(256)->Arg(4096)->Arg(262144)->UseRealTime();
BENCHMARK(BM_ScalarPeak)->UseRealTime();
BENCHMARK(BM_ScalarSqrtDivide)->UseRealTime();

}  // namespace
}  // namespace anisogran

BENCHMARK_MAIN();
