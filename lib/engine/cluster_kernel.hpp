// The normal-force pass on the cluster-pair layout (engine/cluster_pairs.hpp; docs/engine.md,
// "Cluster pairs"): for a normal law with a lane form (Law::force_of on a register,
// force_passes::kHasLaneForm), a frictionless scene, a processor with AVX-512
// (cluster_kernel_supported()). Include it only in engine/force_passes.hpp: its functions are
// compiled for AVX-512 through the target attribute, and called only where the processor has it.
//
// A cluster's four particles are the four lanes of a 256-bit register; every entry (partner j
// and image) broadcasts j's operands to the lanes, masks the lanes that list it, and evaluates
// Eq. (contactmodel) in all of them. The cluster's own forces are summed in registers, each
// entry's reaction is reduced from the lanes into j's slot. Per pair the arithmetic is
// PairKernel::evaluate's with one difference: the image shift is added to x_j before the
// subtraction (x_i - (x_j + s) instead of (x_i - x_j) - s), so a pair's force differs from the
// list pass's (and from contacts()') by the round-off of its overlap, ~1e-12 of it.
#pragma once

#include <immintrin.h>

#include <cstddef>
#include <vector>

#include "engine/cluster_pairs.hpp"
#include "engine/force_loop.hpp"
#include "engine/parallel.hpp"

// GCC 12 warns inside its own AVX-512 headers that the "undefined" register some intrinsics
// start from is used uninitialized (it is not: every lane is overwritten).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wpsabi"

namespace anisogran::cluster_kernel {

// The four lanes of a cluster in a 256-bit register; a lane mask is its low four bits.
struct Lanes {
  using V = __m256d;
  ANISOGRAN_CLUSTER_TARGET static V load(const double* p) { return _mm256_loadu_pd(p); }
  ANISOGRAN_CLUSTER_TARGET static void store(double* p, V a) { _mm256_storeu_pd(p, a); }
  ANISOGRAN_CLUSTER_TARGET static V broadcast(double a) { return _mm256_set1_pd(a); }
  ANISOGRAN_CLUSTER_TARGET static V zero() { return _mm256_setzero_pd(); }
  ANISOGRAN_CLUSTER_TARGET static unsigned less(V a, V b) {
    return _mm256_cmp_pd_mask(a, b, _CMP_LT_OQ);
  }
  ANISOGRAN_CLUSTER_TARGET static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  ANISOGRAN_CLUSTER_TARGET static V keep(unsigned lanes, V a) {
    return _mm256_maskz_mov_pd(static_cast<__mmask8>(lanes), a);
  }
  // slot[0..2] += the sums of a[0], a[1], a[2] over the lanes (slot[3] += 0), one 4-double
  // load and store: a whole load takes an earlier store's value from the store buffer, where a
  // masked one of three doubles would wait for it.
  ANISOGRAN_CLUSTER_TARGET static void add_sums(const V a[3], double* slot) {
    const V xy = _mm256_hadd_pd(a[0], a[1]);                // x0+x1, y0+y1, x2+x3, y2+y3
    const V z = _mm256_hadd_pd(a[2], _mm256_setzero_pd());  // z0+z1, 0, z2+z3, 0
    const V sum = _mm256_permute2f128_pd(xy, z, 0x20) + _mm256_permute2f128_pd(xy, z, 0x31);
    _mm256_storeu_pd(slot, _mm256_loadu_pd(slot) + sum);
  }
};

constexpr std::size_t kWidth = ClusterPairs::kWidth;
static_assert(kWidth == 4 && ClusterScratch::kSlot == 4, "Lanes holds four doubles");
constexpr std::size_t kQuantities = ClusterScratch::kQuantities;
constexpr std::size_t kRadius = ClusterScratch::kRadius, kVelocity = ClusterScratch::kVelocity;

// The clusters' operands from the particles (ClusterScratch::operands), in one parallel pass
// (where the integrator has not staged them, Simulation::step_once);
// the reaction slots (ClusterScratch::reaction) zeroed where they are new (BodyPass::apply zeroes
// them as it reads them).
inline void prepare(const ParticleArrays& particles, const std::vector<double>& velocity,
                    std::size_t cluster_count, ClusterScratch& scratch) {
  const std::size_t n = particles.size();
  if (scratch.operands.size() != kQuantities * kWidth * cluster_count)
    scratch.operands.assign(kQuantities * kWidth * cluster_count, 0.0);  // padding lanes: zero
  constexpr std::size_t slot = ClusterScratch::kSlot;
  if (scratch.reaction.size() != slot * n) scratch.reaction.assign(slot * n, 0.0);
  const double* __restrict x = particles.position.data();
  const double* __restrict v = velocity.data();
  const double* __restrict r = particles.radius.data();
  double* __restrict out = scratch.operands.data();
  for_each_particle(static_cast<std::int64_t>(n), [=](std::size_t i) {
    ClusterScratch::stage(out, i, x, v);
    out[ClusterScratch::operand(i, kRadius)] = r[i];
  });
}

// A cluster's operands and its own force sums, in registers.
struct ClusterRegisters {
  Lanes::V x[3], v[3], r, f[3];
};

// The entries [from, to) of one cluster, its force sums into cluster.f, the reactions into
// their partners' slots. kShifted: the entries of a periodic image (the shift s added to x_j);
// without, x_j is taken as it is (the same arithmetic, six instructions fewer an entry).
template <bool kShifted, class Law>
ANISOGRAN_CLUSTER_TARGET inline void run_entries(const Law& law, const ClusterPairs& layout,
                                                 const ForceInput& input, const double* operands,
                                                 std::int32_t from, std::int32_t to,
                                                 ClusterRegisters& cluster, double* reaction) {
  using L = Lanes;
  using V = L::V;
  const double* shift = input.image_shift.data();
  const std::int32_t* partner = layout.partner().data();
  const std::uint8_t* image = layout.image().data();
  const std::uint8_t* listed = layout.lanes().data();
  const V rate[3] = {L::broadcast(input.strain_rate[0]), L::broadcast(input.strain_rate[1]),
                     L::broadcast(input.strain_rate[2])};
  const V one = L::broadcast(1.0);
  for (std::int32_t e = from; e < to; ++e) {
    const std::size_t k = static_cast<std::size_t>(e);
    const std::size_t j = static_cast<std::size_t>(partner[k]);
    // j's operands from its cluster's lane: the kernel reads no other copy of the particles.
    const double* pj = operands + ClusterScratch::operand(j, 0);
    V l[3];
    if constexpr (kShifted) {
      const double* s = shift + 3 * image[k];
      for (std::size_t a = 0; a < 3; ++a) l[a] = cluster.x[a] - L::broadcast(pj[a * kWidth] + s[a]);
    } else {
      for (std::size_t a = 0; a < 3; ++a) l[a] = cluster.x[a] - L::broadcast(pj[a * kWidth]);
    }
    const V contact_distance = cluster.r + L::broadcast(pj[kRadius * kWidth]);
    const V distance2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    const unsigned touching = L::less(distance2, contact_distance * contact_distance) & listed[k];
    // Skipping the entries that touch in no lane measured 1.1x faster than computing them
    // masked (docs/performance.md).
    if (touching == 0) continue;
    const V distance = L::sqrt(distance2);
    const V inverse_distance = one / distance;
    // Relative velocity with the affine streaming, -rate o l (PairKernel::evaluate).
    V g[3];
    for (std::size_t a = 0; a < 3; ++a)
      g[a] = cluster.v[a] - L::broadcast(pj[(kVelocity + a) * kWidth]) - rate[a] * l[a];
    const V overlap_rate = -(g[0] * l[0] + g[1] * l[1] + g[2] * l[2]) * inverse_distance;
    const V normal_force = law.force_of(contact_distance - distance, overlap_rate);
    // Lanes that do not touch (or are not listed, or lie past N) are zero, so the sums need
    // no mask: their unit scale may be infinite (a padding lane at distance 0).
    const V unit_scale = L::keep(touching, normal_force * inverse_distance);
    V component[3];
    for (std::size_t a = 0; a < 3; ++a) {
      component[a] = unit_scale * l[a];
      cluster.f[a] = cluster.f[a] + component[a];
    }
    L::add_sums(component, reaction + ClusterScratch::kSlot * j);
  }
}

// The clusters [begin, end): their particles' own pair forces into force (3 per particle,
// assigned), their partners' reactions added into reaction (4 per particle). A cluster's
// entries in the box come first, then those of an image (ClusterPairs::shifted_first).
template <class Law>
ANISOGRAN_CLUSTER_TARGET void run_clusters(const Law& law, const ClusterPairs& layout,
                                           const ForceInput& input, const double* operands,
                                           std::size_t begin, std::size_t end, double* force,
                                           double* reaction) {
  using L = Lanes;
  const std::size_t n = layout.particle_count();
  const std::int32_t* first = layout.first().data();
  const std::int32_t* shifted_first = layout.shifted_first().data();
  for (std::size_t c = begin; c < end; ++c) {
    const double* lanes_of = operands + kQuantities * kWidth * c;
    ClusterRegisters cluster;
    for (std::size_t a = 0; a < 3; ++a) {
      cluster.x[a] = L::load(lanes_of + a * kWidth);
      cluster.v[a] = L::load(lanes_of + (kVelocity + a) * kWidth);
      cluster.f[a] = L::zero();
    }
    cluster.r = L::load(lanes_of + kRadius * kWidth);
    run_entries<false>(law, layout, input, operands, first[c], shifted_first[c], cluster, reaction);
    run_entries<true>(law, layout, input, operands, shifted_first[c], first[c + 1], cluster,
                      reaction);
    double lanes[3][kWidth];
    for (std::size_t a = 0; a < 3; ++a) L::store(lanes[a], cluster.f[a]);
    for (std::size_t lane = 0; lane < kWidth && kWidth * c + lane < n; ++lane)
      for (std::size_t a = 0; a < 3; ++a) force[3 * (kWidth * c + lane) + a] = lanes[a][lane];
  }
}

// particles.force = each particle's own listed pairs' normal forces; scratch.reaction = the
// reactions on the partners (4 per particle), to be subtracted (BodyPass::apply). The colours
// run in order, the blocks of a colour on the threads (engine/cluster_pairs.hpp): the same sums
// on any number of threads.
template <class Law>
void normal_forces(const Law& law, const ForceInput& input, const std::vector<double>& velocity,
                   ParticleArrays& particles, ClusterScratch& scratch) {
  const std::size_t n = particles.size();
  ClusterPairs& layout = scratch.layout;
  if (!layout.made_for(input.list)) layout.build(input.list, n);
  // The integrator's staged operands are taken where they are of this list's order (no rebuild
  // since); otherwise (another caller, a rebuild in between) they are made here.
  if (!scratch.staged || !scratch.can_stage(input.list)) {
    prepare(particles, velocity, layout.cluster_count(), scratch);
    scratch.operands_for = input.list.revision();
  }
  scratch.staged = false;
  const double* operands = scratch.operands.data();
  double* force = particles.force.data();
  double* reaction = scratch.reaction.data();
  const std::int32_t* colour_first = layout.colour_first().data();
  const std::int32_t* colour_blocks = layout.colour_blocks().data();
  const std::size_t colours = layout.colour_count();
  const std::int32_t* block_first = layout.block_first().data();
  const auto run_block = [&](std::int32_t b) {
    run_clusters(law, layout, input, operands, static_cast<std::size_t>(block_first[b]),
                 static_cast<std::size_t>(block_first[b + 1]), force, reaction);
  };
#pragma omp parallel if (static_cast <std::int64_t>(n) > kParallelMinimum)
  for (std::size_t k = 0; k < colours; ++k) {
    // The blocks of a colour share no slot: any thread may take any of them, the sums are the
    // same. Static: a thread keeps the same part of the packing from colour to colour (a
    // dynamic schedule measured slower, docs/performance.md).
#pragma omp for schedule(static)
    for (std::int32_t m = colour_first[k]; m < colour_first[k + 1]; ++m)
      run_block(colour_blocks[m]);
  }
}

}  // namespace anisogran::cluster_kernel

#pragma GCC diagnostic pop
