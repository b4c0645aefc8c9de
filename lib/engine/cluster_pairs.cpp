#include "engine/cluster_pairs.hpp"

#include <omp.h>

#include <algorithm>
#include <string>

#include "core/types.hpp"
#include "engine/parallel.hpp"

namespace anisogran {

void ClusterPairs::build(const NeighborList& list, std::size_t particle_count) {
  if (list.first().size() != particle_count + 1)
    throw Error("cluster pairs: the list is of " + std::to_string(list.first().size() - 1) +
                " particles, not " + std::to_string(particle_count));
  const std::size_t clusters = (particle_count + kWidth - 1) / kWidth;
  // Each thread makes the entries of a contiguous range of clusters, concatenated in cluster
  // order afterwards: the layout does not depend on the partition.
  const int threads =
      static_cast<std::int64_t>(particle_count) > kParallelMinimum ? omp_get_max_threads() : 1;
  // Cleared before, so that a share no thread takes (a region given fewer threads) is empty.
  parts_.resize(static_cast<std::size_t>(threads));
  for (Part& part : parts_) {
    part.partner.clear();
    part.image.clear();
    part.lanes.clear();
    part.entries.clear();
    part.unshifted.clear();
  }
#pragma omp parallel num_threads(threads)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t count = static_cast<std::size_t>(omp_get_num_threads());
    Part& part = parts_[t];
    for (std::size_t c = clusters * t / count; c < clusters * (t + 1) / count; ++c)
      add_entries(list, particle_count, c, part);
  }
  first_.assign(1, 0);
  shifted_first_.clear();
  partner_.clear();
  image_.clear();
  lanes_.clear();
  for (const Part& part : parts_) {
    for (std::size_t c = 0; c < part.entries.size(); ++c) {
      shifted_first_.push_back(first_.back() + part.unshifted[c]);
      first_.push_back(first_.back() + part.entries[c]);
    }
    partner_.insert(partner_.end(), part.partner.begin(), part.partner.end());
    image_.insert(image_.end(), part.image.begin(), part.image.end());
    lanes_.insert(lanes_.end(), part.lanes.begin(), part.lanes.end());
  }
  assign_colours(particle_count);
  list_revision_ = list.revision();
  particle_count_ = particle_count;
}

void ClusterPairs::add_entries(const NeighborList& list, std::size_t particle_count, std::size_t c,
                               Part& part) {
  std::vector<Listed>& listed = part.listed;
  listed.clear();
  for (std::size_t lane = 0; lane < kWidth && kWidth * c + lane < particle_count; ++lane) {
    const std::size_t i = kWidth * c + lane;
    for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k) {
      const std::size_t p = static_cast<std::size_t>(k);
      listed.push_back({list.partner()[p], list.image()[p], static_cast<std::uint8_t>(lane)});
    }
  }
  // In the box first (NeighborList::kNoImage), then the images; each by partner.
  const auto shifted = [](const Listed& a) { return a.image != NeighborList::kNoImage; };
  std::sort(listed.begin(), listed.end(), [&](const Listed& a, const Listed& b) {
    if (shifted(a) != shifted(b)) return shifted(b);
    return a.partner != b.partner ? a.partner < b.partner : a.image < b.image;
  });
  const std::size_t before = part.partner.size();
  for (std::size_t k = 0; k < listed.size(); ++k) {
    if (k == 0 || listed[k].partner != listed[k - 1].partner ||
        listed[k].image != listed[k - 1].image) {
      part.partner.push_back(listed[k].partner);
      part.image.push_back(listed[k].image);
      part.lanes.push_back(0);
    }
    part.lanes.back() = static_cast<std::uint8_t>(part.lanes.back() | (1u << listed[k].lane));
  }
  part.entries.push_back(static_cast<std::int32_t>(part.partner.size() - before));
  part.unshifted.push_back(static_cast<std::int32_t>(
      std::count_if(part.image.begin() + static_cast<std::ptrdiff_t>(before), part.image.end(),
                    [](std::uint8_t image) { return image == NeighborList::kNoImage; })));
}

bool ClusterPairs::separates(std::size_t period, std::vector<std::uint64_t>& used) const {
  // used[j]: bit k set once a block of colour k has named partner j. A block's own entries are
  // checked before they are marked, so a block naming a partner twice (two images, two of its
  // clusters) is no conflict.
  std::fill(used.begin(), used.end(), 0);
  for (std::size_t b = 0; b + 1 < block_first_.size(); ++b) {
    const std::uint64_t bit = std::uint64_t{1} << (b % period);
    const std::size_t begin = static_cast<std::size_t>(first_[block_first_[b]]);
    const std::size_t end = static_cast<std::size_t>(first_[block_first_[b + 1]]);
    for (std::size_t e = begin; e < end; ++e)
      if (used[static_cast<std::size_t>(partner_[e])] & bit) return false;
    for (std::size_t e = begin; e < end; ++e) used[static_cast<std::size_t>(partner_[e])] |= bit;
  }
  return true;
}

void ClusterPairs::assign_colours(std::size_t particle_count) {
  const std::size_t clusters = first_.size() - 1;
  const std::size_t blocks = std::min(kBlocks, clusters);
  // Blocks of equal work: cut where the entries (not the clusters) pass b / blocks of their sum,
  // so that the threads of a colour wait for each other as little as possible.
  block_first_.assign(blocks + 1, 0);
  const std::int64_t entries = first_.back();
  for (std::size_t b = 1; b < blocks; ++b) {
    const std::int64_t target =
        entries * static_cast<std::int64_t>(b) / static_cast<std::int64_t>(blocks);
    const auto at = std::lower_bound(first_.begin(), first_.end(), target);
    // At least one cluster a block, so that a cut never repeats.
    block_first_[b] =
        std::clamp(static_cast<std::int32_t>(at - first_.begin()), block_first_[b - 1] + 1,
                   static_cast<std::int32_t>(clusters - (blocks - b)));
  }
  block_first_[blocks] = static_cast<std::int32_t>(clusters);
  // The smallest period that separates the blocks; period = blocks (one colour each) always does.
  std::vector<std::uint64_t> used(particle_count, 0);
  std::size_t period = 1;
  while (period < blocks && !separates(period, used)) ++period;
  std::vector<int> colour(blocks);
  for (std::size_t b = 0; b < blocks; ++b) colour[b] = static_cast<int>(b % period);
  const int colours = blocks == 0 ? 0 : *std::max_element(colour.begin(), colour.end()) + 1;
  colour_first_.assign(static_cast<std::size_t>(colours) + 1, 0);
  for (const int k : colour) ++colour_first_[static_cast<std::size_t>(k) + 1];
  for (int k = 0; k < colours; ++k)
    colour_first_[static_cast<std::size_t>(k) + 1] += colour_first_[static_cast<std::size_t>(k)];
  colour_blocks_.resize(blocks);
  std::vector<std::int32_t> fill(colour_first_.begin(), colour_first_.end() - 1);
  for (std::size_t b = 0; b < blocks; ++b)
    colour_blocks_[static_cast<std::size_t>(fill[static_cast<std::size_t>(colour[b])]++)] =
        static_cast<std::int32_t>(b);
}

bool cluster_kernel_supported() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
}

}  // namespace anisogran
