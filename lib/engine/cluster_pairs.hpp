// The cluster-pair layout of the normal-force pass (docs/engine.md, "Cluster pairs"): the
// listed pairs regrouped so that a SIMD register holds one pair per lane
// (engine/cluster_kernel.hpp). Made from the neighbour list at every build, so it changes
// nothing the list decides: the same pairs, the same images.
//
// A cluster is kWidth consecutive particles (a compact group after a reordering build, the
// particles being in cell order). An entry of a cluster is one (partner j, image) of its
// particles' listed pairs, with the lanes (bit l: particle kWidth c + l) that list it: those in
// the box first, then those of an image, each in increasing partner order; each listed pair is
// in exactly one entry, at one lane.
//
// The partners' reactions are summed into per-particle slots, and two clusters may name one
// partner. So the clusters are cut into kBlocks blocks of consecutive ones (a number fixed by N
// alone: the order may not follow the threads), and the blocks are coloured so that no two
// blocks of one colour name a common partner: the blocks of a colour may run at once, the
// colours run one after another, and every slot is summed in one order (colour, then entry) on
// any number of threads. A block's partners lie in it and in the next layer of cells or so (the
// half stencil looks forward in cell order), so the colours are taken as b mod p for the
// smallest period p that separates them: few colours of equal size, each a barrier of the
// threads (p = kBlocks, a colour per block, always separates them).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/neighbor_list.hpp"
#include "engine/parallel.hpp"
#include "engine/verlet.hpp"

namespace anisogran {

class ClusterPairs {
 public:
  static constexpr std::size_t kWidth = 4;    // particles per cluster, lanes per register
  static constexpr std::size_t kBlocks = 16;  // at most (fewer clusters: one block each);
                                              // below 64, the colour masks' bits

  // The layout of `list` over its `particle_count` particles.
  void build(const NeighborList& list, std::size_t particle_count);
  // Whether build() was last called for this build (or restore) of `list`.
  bool made_for(const NeighborList& list) const {
    return list.revision() != 0 && list_revision_ == list.revision();
  }

  std::size_t particle_count() const { return particle_count_; }
  std::size_t cluster_count() const { return first_.empty() ? 0 : first_.size() - 1; }
  // Entries of cluster c: [first[c], first[c + 1]).
  const std::vector<std::int32_t>& first() const { return first_; }
  // Cluster c's entries in the box (image NeighborList::kNoImage) are [first[c],
  // shifted_first[c]), those of a periodic image [shifted_first[c], first[c + 1]).
  const std::vector<std::int32_t>& shifted_first() const { return shifted_first_; }
  const std::vector<std::int32_t>& partner() const { return partner_; }
  const std::vector<std::uint8_t>& image() const { return image_; }
  const std::vector<std::uint8_t>& lanes() const { return lanes_; }
  // Block b holds clusters [block_first[b], block_first[b + 1]). Blocks of colour k:
  // colour_blocks[colour_first[k] .. colour_first[k + 1]), in increasing order.
  const std::vector<std::int32_t>& block_first() const { return block_first_; }
  const std::vector<std::int32_t>& colour_first() const { return colour_first_; }
  const std::vector<std::int32_t>& colour_blocks() const { return colour_blocks_; }
  std::size_t colour_count() const { return colour_first_.empty() ? 0 : colour_first_.size() - 1; }

 private:
  // One thread's share of a build (kept, so that a build reuses its memory).
  struct Listed {
    std::int32_t partner;
    std::uint8_t image, lane;
  };
  struct Part {
    std::vector<Listed> listed;                             // scratch: one cluster's listed pairs
    std::vector<std::int32_t> partner, entries, unshifted;  // the last two per cluster
    std::vector<std::uint8_t> image, lanes;
  };
  // The entries of cluster c appended to part.
  static void add_entries(const NeighborList& list, std::size_t particle_count, std::size_t c,
                          Part& part);
  void assign_colours(std::size_t particle_count);
  // Whether colour(b) = b mod period gives no two blocks of one colour a common partner.
  bool separates(std::size_t period, std::vector<std::uint64_t>& used) const;

  std::uint64_t list_revision_ = 0;
  std::size_t particle_count_ = 0;
  std::vector<std::int32_t> first_, shifted_first_, partner_;
  std::vector<std::uint8_t> image_, lanes_;
  std::vector<std::int32_t> block_first_, colour_first_, colour_blocks_;
  std::vector<Part> parts_;
};

// What the cluster kernel keeps between steps (PairArrays::cluster): the layout of the current
// list, the clusters' operands and the partners' reaction sums (4 doubles per particle, the last
// 0; zero between force evaluations).
struct ClusterScratch {
  static constexpr std::size_t kSlot = 4;  // doubles per particle in `reaction`: one register
  // Operands, per cluster and quantity kWidth lanes: x, y, z, r (the distance test's, in the
  // cluster's first two cache lines), v_x, v_y, v_z and a zero (the next two); 256 bytes a
  // cluster, zeros past N.
  static constexpr std::size_t kQuantities = 8;
  static constexpr std::size_t kRadius = 3, kVelocity = 4;  // quantity indices
  static std::size_t operand(std::size_t particle, std::size_t quantity) {
    return ClusterPairs::kWidth * (kQuantities * (particle / ClusterPairs::kWidth) + quantity) +
           particle % ClusterPairs::kWidth;
  }
  // Particle i's position and velocity (3 each, at x + 3 i and v + 3 i) into its lanes.
  static void stage(double* operands, std::size_t i, const double* x, const double* v) {
    double* lane = operands + operand(i, 0);
    for (std::size_t a = 0; a < 3; ++a) {
      lane[a * ClusterPairs::kWidth] = x[3 * i + a];
      lane[(kVelocity + a) * ClusterPairs::kWidth] = v[3 * i + a];
    }
  }

  // Whether the integrator may write this step's positions and velocities into `operands`
  // (stage): they hold the particles in the order of this build (or restore) of the list.
  bool can_stage(const NeighborList& list) const {
    return list.revision() != 0 && operands_for == list.revision();
  }

  ClusterPairs layout;
  std::vector<double> operands;
  std::vector<double> reaction;
  // The list revision whose particle order `operands` holds (the radii with it); and whether
  // the positions and velocities of the coming force evaluation are staged there already (the
  // kernel then takes them as they are, and clears it).
  std::uint64_t operands_for = 0;
  bool staged = false;
  // Whether the last force evaluation also ran the next step's first half
  // (ForceInput::next_first_half; the positions and velocities staged), and its largest |u|^2.
  // The integrator takes it and clears it.
  bool next_first_half_done = false;
  double next_first_half_largest_displacement2 = 0;
};

// Whether this processor runs engine/cluster_kernel.hpp's registers (AVX-512 F, DQ and VL), and
// the function attribute that compiles a function for them (the build's flags stay portable).
bool cluster_kernel_supported();
#define ANISOGRAN_CLUSTER_TARGET __attribute__((target("avx512f,avx512dq,avx512vl")))

// The first half of a time step (engine/verlet.hpp) of every particle, a cluster's four at a
// time in AVX-512 registers (engine/cluster_step.cpp), each particle's new position and
// predicted velocity also written into `operands` (ClusterScratch::can_stage); returns
// max_i |u_i|^2. The same numbers as first_half_step particle by particle. Only where
// cluster_kernel_supported().
double first_half_step_staged(const FirstHalfStep& step, double* operands);
// The same for clusters [begin, end) on the calling thread (end past the last cluster: up to
// it).
double first_half_of_clusters(const FirstHalfStep& step, std::size_t begin, std::size_t end,
                              double* operands);

// max over the chunks of kClusterChunk clusters of `particles` of chunk(begin, end) (clusters
// [begin, end), end possibly past the last), on the threads with a static partition: the one
// cut of the first half on its own and of the pass that runs it after the forces
// (BodyPass::apply), so that a thread keeps its particles from one to the other.
inline constexpr std::size_t kClusterChunk = 8;  // clusters: 32 particles, about 6 KB of arrays
template <class Chunk>
double max_over_cluster_chunks(std::size_t particles, const Chunk& chunk) {
  const std::size_t clusters = (particles + ClusterPairs::kWidth - 1) / ClusterPairs::kWidth;
  const std::int64_t chunks =
      static_cast<std::int64_t>((clusters + kClusterChunk - 1) / kClusterChunk);
  double largest = 0.0;
#pragma omp parallel for schedule(static) \
    reduction(max                         \
              : largest) if (static_cast <std::int64_t>(particles) > kParallelMinimum)
  for (std::int64_t k = 0; k < chunks; ++k) {
    const std::size_t begin = kClusterChunk * static_cast<std::size_t>(k);
    largest = std::max(largest, chunk(begin, begin + kClusterChunk));
  }
  return largest;
}

}  // namespace anisogran
