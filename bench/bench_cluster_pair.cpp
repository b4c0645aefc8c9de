// The cluster-pair layout (issue 28 item 1, docs/performance.md "The cluster-pair layout,
// measured") timed before it is built into the engine: the normal forces of the linear law on
// bench_engine's dense paper packing (N = 9261, nu = 0.70, one thread) computed
//   BM_ScalarNormalForces  as the engine does: the pair pass (PairPassOf<LinearSpringDashpot>)
//                          and the reactions summed per partner (the body pass's part)
//   BM_ClusterListBuild    the cluster entries made from the list (at every list build)
//   BM_ClusterPair/W       W consecutive particles of the cell order form a cluster, held as W
//                          SIMD lanes (W = 4: 256-bit, W = 8: 512-bit AVX-512 registers); every
//                          partner j of the cluster's listed pairs is one entry, its operands
//                          broadcast to all lanes and the lanes that list it masked, the
//                          cluster's forces kept in registers and j's reaction reduced from them
// with ns per listed pair for both, and for the cluster kernel the entries per listed pair and
// the share of lanes that do work (the listed pairs over W times the entries); /4x2 takes two
// entries of a cluster of four in one 512-bit register; compact:1 orders the particles within
// their cells along a Morton curve first, so that a cluster is compact. The pruning is
// the ideal one: an entry exists only where a listed pair does, so no candidate pair is computed
// that the list did not keep. The cluster kernel's forces are checked against the engine's on
// every run (the benchmark fails on a difference beyond round-off), so the time is that of the
// same physics.
#include <benchmark/benchmark.h>
#include <immintrin.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/force_passes.hpp"
#include "listed_packing.hpp"
#include "scene/laws/linear_spring_dashpot.hpp"

// GCC 12 warns inside its own AVX-512 headers that the "undefined" register its 256-bit extracts
// and casts start from is used uninitialized (it is not: every lane is overwritten).
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace anisogran {
namespace {

using paper_bench::ListedPacking;
using paper_bench::per_pair_counters;

constexpr double kStiffness = 1e8;  // kg/s^2, the paper scene's k
constexpr double kDamping = 1.0;    // kg/s, its gamma

#define ANISOGRAN_AVX512 __attribute__((target("avx512f,avx512dq,avx512vl")))

bool has_avx512() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
}

// The lanes of one cluster: W doubles in one register, per-lane masks as bits.
struct Lanes4 {
  static constexpr int kWidth = 4;
  using V = __m256d;
  ANISOGRAN_AVX512 static V load(const double* p) { return _mm256_loadu_pd(p); }
  ANISOGRAN_AVX512 static void store(double* p, V a) { _mm256_storeu_pd(p, a); }
  ANISOGRAN_AVX512 static V broadcast(double a) { return _mm256_set1_pd(a); }
  ANISOGRAN_AVX512 static V zero() { return _mm256_setzero_pd(); }
  ANISOGRAN_AVX512 static unsigned less(V a, V b) { return _mm256_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  ANISOGRAN_AVX512 static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  ANISOGRAN_AVX512 static V keep(unsigned lanes, V a) {
    return _mm256_maskz_mov_pd(static_cast<__mmask8>(lanes), a);
  }
  // sums[0..2] += (the sums of a[0], a[1], a[2] over the lanes), one vector for the three
  // (sums[3] += 0): four doubles, so that the load is whole and takes the value of an earlier
  // store to them from the store buffer (a masked load of three waits for the store instead).
  ANISOGRAN_AVX512 static void add_sums(const V a[3], double* sums) {
    const V xy = _mm256_hadd_pd(a[0], a[1]);                // x0+x1, y0+y1, x2+x3, y2+y3
    const V z = _mm256_hadd_pd(a[2], _mm256_setzero_pd());  // z0+z1, 0, z2+z3, 0
    const V sum = _mm256_permute2f128_pd(xy, z, 0x20) + _mm256_permute2f128_pd(xy, z, 0x31);
    _mm256_storeu_pd(sums, _mm256_loadu_pd(sums) + sum);
  }
};

struct Lanes8 {
  static constexpr int kWidth = 8;
  using V = __m512d;
  ANISOGRAN_AVX512 static V load(const double* p) { return _mm512_loadu_pd(p); }
  ANISOGRAN_AVX512 static void store(double* p, V a) { _mm512_storeu_pd(p, a); }
  ANISOGRAN_AVX512 static V broadcast(double a) { return _mm512_set1_pd(a); }
  ANISOGRAN_AVX512 static V zero() { return _mm512_setzero_pd(); }
  ANISOGRAN_AVX512 static unsigned less(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  ANISOGRAN_AVX512 static V sqrt(V a) { return _mm512_sqrt_pd(a); }
  ANISOGRAN_AVX512 static V keep(unsigned lanes, V a) {
    return _mm512_maskz_mov_pd(static_cast<__mmask8>(lanes), a);
  }
  ANISOGRAN_AVX512 static void add_sums(const V a[3], double* sums) {
    Lanes4::V halves[3];
    for (int k = 0; k < 3; ++k)
      halves[k] = _mm512_castpd512_pd256(a[k]) + _mm512_extractf64x4_pd(a[k], 1);
    Lanes4::add_sums(halves, sums);
  }
  // Two entries in one register, four lanes each (the cluster of four, twice).
  ANISOGRAN_AVX512 static V load_twice(const double* p) {
    return _mm512_broadcast_f64x4(_mm256_loadu_pd(p));
  }
  ANISOGRAN_AVX512 static V broadcast_halves(double low, double high) {
    return _mm512_insertf64x4(_mm512_set1_pd(low), _mm256_set1_pd(high), 1);
  }
  ANISOGRAN_AVX512 static void add_half_sums(const V a[3], double* low_sums, double* high_sums) {
    Lanes4::V low[3], high[3];
    for (int k = 0; k < 3; ++k) {
      low[k] = _mm512_castpd512_pd256(a[k]);
      high[k] = _mm512_extractf64x4_pd(a[k], 1);
    }
    Lanes4::add_sums(low, low_sums);
    Lanes4::add_sums(high, high_sums);
  }
  ANISOGRAN_AVX512 static void store_half_sum(double* p, V a) {
    Lanes4::store(p, _mm512_castpd512_pd256(a) + _mm512_extractf64x4_pd(a, 1));
  }
};

// Cluster c holds particles W c ... W c + W - 1 of the cell order; its entries are the distinct
// (partner, image) of those particles' listed pairs, in increasing partner order, each with the
// lanes (bit l: particle W c + l) whose listed pair it is.
struct ClusterList {
  int width = 0;
  std::size_t clusters = 0;
  std::vector<std::int32_t> first;  // cluster c's entries: first[c] .. first[c + 1]
  std::vector<std::int32_t> partner;
  std::vector<std::uint8_t> image;
  std::vector<std::uint8_t> lanes;

  ClusterList(const NeighborList& list, std::size_t n, int w)
      : width(w), clusters((n + static_cast<std::size_t>(w) - 1) / static_cast<std::size_t>(w)) {
    struct Listed {
      std::int32_t partner;
      std::uint8_t image, lane;
    };
    std::vector<Listed> pairs;
    first.push_back(0);
    for (std::size_t c = 0; c < clusters; ++c) {
      pairs.clear();
      for (int lane = 0; lane < w; ++lane) {
        const std::size_t i = static_cast<std::size_t>(w) * c + static_cast<std::size_t>(lane);
        if (i >= n) break;
        for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k)
          pairs.push_back({list.partner()[static_cast<std::size_t>(k)],
                           list.image()[static_cast<std::size_t>(k)],
                           static_cast<std::uint8_t>(lane)});
      }
      std::sort(pairs.begin(), pairs.end(), [](const Listed& a, const Listed& b) {
        return a.partner != b.partner ? a.partner < b.partner : a.image < b.image;
      });
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        if (k == 0 || pairs[k].partner != pairs[k - 1].partner ||
            pairs[k].image != pairs[k - 1].image) {
          partner.push_back(pairs[k].partner);
          image.push_back(pairs[k].image);
          lanes.push_back(0);
        }
        lanes.back() = static_cast<std::uint8_t>(lanes.back() | (1u << pairs[k].lane));
      }
      first.push_back(static_cast<std::int32_t>(partner.size()));
    }
  }
};

// The operands of the clusters, lane-major per quantity: soa[(7 c + q) W + l] for quantity q
// (x, y, z, v_x, v_y, v_z, r) of particle W c + l; lanes past N hold zeros and are never listed.
void pack_clusters(const ParticleArrays& particles, std::size_t width, std::size_t clusters,
                   std::vector<double>& soa) {
  const std::size_t n = particles.size();
  soa.assign(7 * width * clusters, 0.0);
  const double* x = particles.position.data();
  const double* v = particles.velocity.data();
  const double* r = particles.radius.data();
  for (std::size_t i = 0; i < n; ++i) {
    double* cluster = soa.data() + 7 * width * (i / width) + i % width;
    for (std::size_t a = 0; a < 3; ++a) {
      cluster[a * width] = x[3 * i + a];
      cluster[(3 + a) * width] = v[3 * i + a];
    }
    cluster[6 * width] = r[i];
  }
}

// A cluster's operand in every entry's lanes, and an entry's (the second entry's from b).
template <class L, int Entries>
ANISOGRAN_AVX512 typename L::V cluster_operand(const double* lanes) {
  if constexpr (Entries == 1)
    return L::load(lanes);
  else
    return L::load_twice(lanes);
}
template <class L, int Entries>
ANISOGRAN_AVX512 typename L::V entry_operand(double a, double b) {
  if constexpr (Entries == 1)
    return L::broadcast(a);
  else
    return L::broadcast_halves(a, b);
}

// f = the normal forces of the linear law (Eq. contactmodel) of every listed pair, on both
// particles; the same arithmetic per pair as PairKernel::evaluate, except the image shift added
// to x_j (one scalar add instead of a lane-wide subtraction). Entries is how many entries one
// register takes at once: 1 (its lanes are the cluster's), or 2 with L = Lanes8 (clusters of
// four, the entry e in the low half, e + 1 in the high).
template <class L, int Entries>
ANISOGRAN_AVX512 void cluster_normal_forces(const ClusterList& clusters,
                                            const ParticleArrays& particles,
                                            const ForceInput& input, std::vector<double>& soa,
                                            std::vector<double>& reaction,
                                            std::vector<double>& force) {
  using V = typename L::V;
  constexpr std::size_t w = L::kWidth / Entries;  // particles per cluster
  static_assert(Entries == 1 || (Entries == 2 && L::kWidth == 8));
  const std::size_t n = particles.size();
  pack_clusters(particles, w, clusters.clusters, soa);
  force.resize(3 * n);
  reaction.assign(4 * n, 0.0);  // the reactions summed per partner, 4 doubles each
  const double* x = particles.position.data();
  const double* v = particles.velocity.data();
  const double* r = particles.radius.data();
  const double* shift = input.image_shift.data();
  const std::int32_t* partner = clusters.partner.data();
  const std::uint8_t* image = clusters.image.data();
  const std::uint8_t* listed = clusters.lanes.data();
  const V rate[3] = {L::broadcast(input.strain_rate[0]), L::broadcast(input.strain_rate[1]),
                     L::broadcast(input.strain_rate[2])};
  const V stiffness = L::broadcast(kStiffness), damping = L::broadcast(kDamping);
  const V one = L::broadcast(1.0);
  double* f = force.data();
  double* reactions = reaction.data();
  for (std::size_t c = 0; c < clusters.clusters; ++c) {
    const double* cluster = soa.data() + 7 * w * c;
    V xi[3], vi[3];
    for (std::size_t a = 0; a < 3; ++a) {
      xi[a] = cluster_operand<L, Entries>(cluster + a * w);
      vi[a] = cluster_operand<L, Entries>(cluster + (3 + a) * w);
    }
    const V ri = cluster_operand<L, Entries>(cluster + 6 * w);
    V fi[3] = {L::zero(), L::zero(), L::zero()};
    const std::int32_t end = clusters.first[c + 1];
    for (std::int32_t e = clusters.first[c]; e < end; e += Entries) {
      const std::size_t j = static_cast<std::size_t>(partner[e]);
      const double* s = shift + 3 * image[e];
      // The second entry of a register, or with none left the first again, its lanes masked.
      const bool second = Entries == 2 && e + 1 < end;
      const std::size_t j2 = second ? static_cast<std::size_t>(partner[e + 1]) : j;
      const double* s2 = second ? shift + 3 * image[e + 1] : s;
      const unsigned listed_lanes =
          Entries == 1 ? listed[e] : listed[e] | (second ? listed[e + 1] << 4 : 0u);
      V l[3];
      for (std::size_t a = 0; a < 3; ++a)
        l[a] = xi[a] - entry_operand<L, Entries>(x[3 * j + a] + s[a], x[3 * j2 + a] + s2[a]);
      const V contact_distance = ri + entry_operand<L, Entries>(r[j], r[j2]);
      const V distance2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
      const unsigned touching =
          L::less(distance2, contact_distance * contact_distance) & listed_lanes;
      if (touching == 0) continue;
      const V distance = L::sqrt(distance2);
      const V inverse_distance = one / distance;
      V g[3];
      for (std::size_t a = 0; a < 3; ++a)
        g[a] = vi[a] - entry_operand<L, Entries>(v[3 * j + a], v[3 * j2 + a]) - rate[a] * l[a];
      const V overlap_rate = -(g[0] * l[0] + g[1] * l[1] + g[2] * l[2]) * inverse_distance;
      const V normal_force = stiffness * (contact_distance - distance) + damping * overlap_rate;
      // The lanes that do not touch (or are not listed, or past N) set to zero, so that the
      // sums below need no mask (their unit scale may be infinite: a padding lane at d = 0).
      const V unit_scale = L::keep(touching, normal_force * inverse_distance);
      V component[3];
      for (std::size_t a = 0; a < 3; ++a) {
        component[a] = unit_scale * l[a];
        fi[a] = fi[a] + component[a];
      }
      if constexpr (Entries == 1)
        L::add_sums(component, reactions + 4 * j);
      else
        L::add_half_sums(component, reactions + 4 * j, reactions + 4 * j2);  // j2 = j: lanes 0
    }
    double lanes[3][w];
    for (std::size_t a = 0; a < 3; ++a) {
      if constexpr (Entries == 1)
        L::store(lanes[a], fi[a]);
      else
        L::store_half_sum(lanes[a], fi[a]);
    }
    for (std::size_t lane = 0; lane < w && w * c + lane < n; ++lane)
      for (std::size_t a = 0; a < 3; ++a) f[3 * (w * c + lane) + a] = lanes[a][lane];
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = 0; a < 3; ++a) f[3 * i + a] -= reactions[4 * i + a];
}

// The engine's normal forces: the pair pass, then each particle's reactions in increasing pair
// order (the body pass's sum).
void scalar_normal_forces(const force_passes::PairPass& pass, ListedPacking& packing,
                          std::vector<double>& pair_force) {
  ParticleArrays& particles = packing.particles;
  pass.compute(packing.input, particles.velocity, particles, pair_force);
  const std::int32_t* partner_first = packing.list.partner_first().data();
  const std::int32_t* partner_pairs = packing.list.partner_pairs().data();
  double* f = particles.force.data();
  for (std::size_t j = 0; j < particles.size(); ++j) {
    double reaction[3];
    force_passes::sum_over_partner_pairs(partner_first, partner_pairs, j, pair_force.data(),
                                         reaction);
    for (int a = 0; a < 3; ++a) f[3 * j + a] -= reaction[a];
  }
}

void BM_ScalarNormalForces(benchmark::State& bench) {
  omp_set_num_threads(1);
  ListedPacking& packing = paper_bench::listed_packing();
  const force_passes::PairPassOf<LinearSpringDashpot> pass(
      LinearSpringDashpot(kStiffness, kDamping));
  std::vector<double> pair_force;
  for (auto _ : bench) {
    scalar_normal_forces(pass, packing, pair_force);
    benchmark::ClobberMemory();
  }
  per_pair_counters(bench, packing.list);
}

// The dense packing with its particles first put in Morton order of a fine grid (256 per axis),
// then in cell order by the list's build: its counting sort is stable, so within a cell the
// particles follow the Morton curve and a cluster of consecutive ones is compact.
ListedPacking& compact_packing() {
  static ListedPacking listed([] {
    PackingState state = paper_bench::dense_paper_packing();
    const std::size_t n = state.particles.size();
    const auto spread = [](std::uint64_t a) {  // 8 bits to every third of 24
      std::uint64_t out = 0;
      for (int bit = 0; bit < 8; ++bit) out |= ((a >> bit) & 1u) << (3 * bit);
      return out;
    };
    std::vector<std::uint64_t> key(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t code = 0;
      for (int a = 0; a < 3; ++a) {
        const double unit = state.particles.position[i][a] / state.box.lengths[a];
        const auto cell = static_cast<std::uint64_t>(
            std::clamp(unit - std::floor(unit), 0.0, 1.0 - 1e-12) * 256.0);
        code |= spread(cell) << a;
      }
      key[i] = code;
    }
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    Particles sorted = state.particles;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = order[k];
      sorted.id[k] = state.particles.id[i];
      sorted.radius[k] = state.particles.radius[i];
      sorted.mass[k] = state.particles.mass[i];
      sorted.position[k] = state.particles.position[i];
      sorted.velocity[k] = state.particles.velocity[i];
    }
    state.particles = sorted;
    return state;
  }());
  return listed;
}

template <class L, int Entries>
void BM_ClusterPair(benchmark::State& bench) {
  if (!has_avx512()) {
    bench.SkipWithError("skipped: the cluster kernel needs AVX-512 (F, DQ, VL), absent here");
    return;
  }
  omp_set_num_threads(1);
  ListedPacking& packing = bench.range(0) == 1 ? compact_packing() : paper_bench::listed_packing();
  const ClusterList clusters(packing.list, packing.particles.size(), L::kWidth / Entries);
  std::vector<double> soa, reaction, force;

  // The same physics: every particle's force against the engine's, to round-off.
  const force_passes::PairPassOf<LinearSpringDashpot> pass(
      LinearSpringDashpot(kStiffness, kDamping));
  std::vector<double> pair_force;
  scalar_normal_forces(pass, packing, pair_force);
  cluster_normal_forces<L, Entries>(clusters, packing.particles, packing.input, soa, reaction,
                                    force);
  double largest = 0.0, difference = 0.0;
  for (std::size_t k = 0; k < force.size(); ++k) {
    largest = std::max(largest, std::abs(packing.particles.force[k]));
    difference = std::max(difference, std::abs(force[k] - packing.particles.force[k]));
  }
  if (!(difference <= 1e-12 * largest)) {
    bench.SkipWithError(("the cluster forces differ from the engine's by " +
                         std::to_string(difference / largest) + " of the largest")
                            .c_str());
    return;
  }

  for (auto _ : bench) {
    cluster_normal_forces<L, Entries>(clusters, packing.particles, packing.input, soa, reaction,
                                      force);
    benchmark::ClobberMemory();
  }
  per_pair_counters(bench, packing.list);
  const double entries = static_cast<double>(clusters.partner.size());
  const double listed = static_cast<double>(packing.list.pair_count());
  const double touching =
      static_cast<double>(pass.contacts(packing.input, packing.particles).size());
  bench.counters["entries_per_listed_pair"] = entries / listed;
  bench.counters["listed_lane_share"] = listed / (L::kWidth / Entries * entries);
  bench.counters["touching_lane_share"] = touching / (L::kWidth / Entries * entries);
  bench.counters["largest_force_difference"] = difference / largest;
}

// What the layout adds to a list build (bench_engine's BM_NeighborListBuild times the build):
// the entries of every cluster from the list, as at every rebuild of a run.
void BM_ClusterListBuild(benchmark::State& bench) {
  const ListedPacking& packing = paper_bench::listed_packing();
  for (auto _ : bench) {
    const ClusterList clusters(packing.list, packing.particles.size(),
                               static_cast<int>(bench.range(0)));
    benchmark::DoNotOptimize(clusters.partner.data());
  }
}

BENCHMARK(BM_ClusterListBuild)
    ->ArgName("width")
    ->Arg(4)
    ->Arg(8)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScalarNormalForces)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_ClusterPair<Lanes4, 1>)
    ->Name("BM_ClusterPair/4")
    ->ArgName("compact")
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);
BENCHMARK(BM_ClusterPair<Lanes8, 1>)
    ->Name("BM_ClusterPair/8")
    ->ArgName("compact")
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);
BENCHMARK(BM_ClusterPair<Lanes8, 2>)
    ->Name("BM_ClusterPair/4x2")
    ->ArgName("compact")
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace anisogran

BENCHMARK_MAIN();
