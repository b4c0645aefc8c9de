#include "engine/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "engine/parallel.hpp"

namespace anisogran {

namespace {

// Image code of n in {-1, 0, 1}^3.
constexpr int image_code(const int n[3]) { return (n[0] + 1) * 9 + (n[1] + 1) * 3 + (n[2] + 1); }
constexpr int kInTheBox[3] = {0, 0, 0};
static_assert(image_code(kInTheBox) == NeighborList::kNoImage);

// Offsets to visit along one axis of n cells without visiting a cell twice (with fewer than three
// cells, -1 and +1 name the same or the own cell; the minimum image picks the near copy).
std::vector<int> axis_offsets(int n) {
  if (n >= 3) return {-1, 0, 1};
  if (n == 2) return {0, 1};
  return {0};
}

// Cells per axis, at least `range` wide; capped near 2N cells so a dilute gas in a large box
// does not allocate a huge, empty grid.
std::array<int, 3> cells_per_axis(const Vec3& lengths, double range, std::size_t n) {
  std::array<int, 3> cells;
  for (int a = 0; a < 3; ++a) cells[a] = std::max(1, static_cast<int>(lengths[a] / range));
  const double cap = std::max(27.0, 2.0 * static_cast<double>(n));
  const double total = static_cast<double>(cells[0]) * cells[1] * cells[2];
  if (total > cap) {
    const double shrink = std::cbrt(cap / total);
    for (int a = 0; a < 3; ++a) cells[a] = std::max(1, static_cast<int>(cells[a] * shrink));
  }
  return cells;
}

// Cells to visit from a particle's cell. With at least three cells per axis (`half`), a half
// stencil: the 13 "forward" neighbours in full, the own cell only for partners of higher index,
// so each pair is met once. With fewer cells a neighbour can be forward and backward at once, so
// the whole (deduplicated) stencil is visited, keeping partners of higher index.
struct StencilCell {
  int offset[3];
  bool own;  // the particle's own cell
};

std::vector<StencilCell> stencil_of(std::array<int, 3> cells, bool half) {
  std::vector<StencilCell> stencil;
  const std::vector<int> offsets[3] = {axis_offsets(cells[0]), axis_offsets(cells[1]),
                                       axis_offsets(cells[2])};
  for (int ox : offsets[0])
    for (int oy : offsets[1])
      for (int oz : offsets[2]) {
        const bool own = ox == 0 && oy == 0 && oz == 0;
        const bool forward = ox > 0 || (ox == 0 && (oy > 0 || (oy == 0 && oz > 0)));
        if (!half || own || forward) stencil.push_back({{ox, oy, oz}, own || !half});
      }
  return stencil;
}

}  // namespace

NeighborList::NeighborList(double skin) : skin_(skin) {
  if (!(skin >= 0) || !std::isfinite(skin))
    throw Error("neighbour list: skin " + std::to_string(skin) + " m; expected >= 0");
}

std::array<double, 81> NeighborList::image_shifts(const Vec3& lengths) {
  std::array<double, 81> shift{};
  for (int nx = -1; nx <= 1; ++nx)
    for (int ny = -1; ny <= 1; ++ny)
      for (int nz = -1; nz <= 1; ++nz) {
        const int n[3] = {nx, ny, nz};
        const int code = image_code(n);
        for (int a = 0; a < 3; ++a) shift[3 * code + a] = n[a] * lengths[a];
      }
  return shift;
}

NeighborList::Saved NeighborList::saved() const {
  return {range_, builds_,  reference_lengths_, reference_position_,
          first_, partner_, partner_first_,     partner_pairs_,
          image_};
}

void NeighborList::restore(const Saved& saved, std::size_t particle_count) {
  const std::size_t pairs = saved.partner.size();
  const bool consistent = saved.reference_position.size() == 3 * particle_count &&
                          saved.first.size() == particle_count + 1 &&
                          saved.partner_first.size() == particle_count + 1 &&
                          saved.image.size() == pairs && saved.partner_pairs.size() == pairs;
  if (!consistent)
    throw Error("neighbour list: the saved list does not fit " + std::to_string(particle_count) +
                " particles");
  const auto in_range = [&](const std::vector<std::int32_t>& indices, std::size_t bound) {
    return std::all_of(indices.begin(), indices.end(), [&](std::int32_t k) {
      return k >= 0 && static_cast<std::size_t>(k) < bound;
    });
  };
  const auto offsets = [&](const std::vector<std::int32_t>& first) {
    return first.front() == 0 && static_cast<std::size_t>(first.back()) == pairs &&
           std::is_sorted(first.begin(), first.end());
  };
  if (!offsets(saved.first) || !offsets(saved.partner_first) ||
      !in_range(saved.partner, particle_count) || !in_range(saved.partner_pairs, pairs) ||
      std::any_of(saved.image.begin(), saved.image.end(), [](std::uint8_t c) { return c >= 27; }))
    throw Error("neighbour list: the saved list has an index out of range");
  range_ = saved.range;
  builds_ = saved.builds;
  reference_lengths_ = saved.reference_lengths;
  reference_position_ = saved.reference_position;
  first_ = saved.first;
  partner_ = saved.partner;
  partner_first_ = saved.partner_first;
  partner_pairs_ = saved.partner_pairs;
  image_ = saved.image;
  revision_ = next_revision();
}

std::uint64_t NeighborList::next_revision() {
  static std::atomic<std::uint64_t> revisions{0};
  return ++revisions;
}

bool NeighborList::valid(double max_displacement_squared, const Vec3& lengths) const {
  const double stretch = (lengths.array() / reference_lengths_.array()).minCoeff();
  return 2.0 * std::sqrt(max_displacement_squared) + (1.0 - stretch) * range_ < skin_;
}

void NeighborList::build(ParticleArrays& particles, const Vec3& lengths, bool reorder) {
  const std::size_t n = particles.size();
  const double max_radius =
      n == 0 ? 0.0 : *std::max_element(particles.radius.begin(), particles.radius.end());
  range_ = 2.0 * max_radius + skin_;
  for (int a = 0; a < 3; ++a)
    if (!(lengths[a] > 2.0 * range_))
      throw Error("neighbour list: box length L_" + std::string(1, "xyz"[a]) + " = " +
                  std::to_string(lengths[a]) +
                  " m is not larger than twice the interaction range " + std::to_string(range_) +
                  " m (2 r_max + skin); the periodic images would interact");
  const std::array<int, 3> cells = cells_per_axis(lengths, range_, n);
  sort_into_cells(particles, lengths, cells, reorder);
  reference_position_ = particles.position;
  reference_lengths_ = lengths;
  find_pairs(particles, lengths, cells, max_radius);
  transpose(n);
  ++builds_;
  revision_ = next_revision();
}

void NeighborList::sort_into_cells(ParticleArrays& particles, const Vec3& lengths,
                                   std::array<int, 3> cells, bool reorder) {
  const std::size_t n = particles.size();
  const std::size_t cell_count = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];
  // Wrap and bin (counting sort by cell index, x slowest). The scratch arrays are members, so
  // that a build allocates nothing once the sizes have settled.
  cell_of_.resize(n);
  {
    double* __restrict position = particles.position.data();
    std::int32_t* __restrict cell_of = cell_of_.data();
    const double length[3] = {lengths[0], lengths[1], lengths[2]};
    const int cell_counts[3] = {cells[0], cells[1], cells[2]};
    for_each_particle(static_cast<std::int64_t>(n), [=](std::size_t i) {
      int c[3];
      for (int a = 0; a < 3; ++a) {
        double& x = position[3 * i + a];
        x -= length[a] * std::floor(x / length[a]);
        if (x >= length[a]) x = 0.0;  // floor round-off at the upper face
        c[a] = std::min(cell_counts[a] - 1, static_cast<int>(x / length[a] * cell_counts[a]));
      }
      cell_of[i] = (c[0] * cell_counts[1] + c[1]) * cell_counts[2] + c[2];
    });
  }
  cell_start_.assign(cell_count + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_members_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    cell_members_[static_cast<std::size_t>(fill_[cell_of_[i]]++)] = static_cast<std::int32_t>(i);
  if (reorder) {
    particles.permute(cell_members_);
    fill_.resize(n);
    for (std::size_t k = 0; k < n; ++k) fill_[k] = cell_of_[cell_members_[k]];
    cell_of_.swap(fill_);
    for (std::size_t k = 0; k < n; ++k) cell_members_[k] = static_cast<std::int32_t>(k);
  }
}

void NeighborList::find_pairs(const ParticleArrays& particles, const Vec3& lengths,
                              std::array<int, 3> cells, double max_radius) {
  const std::size_t n = particles.size();
  const bool half = cells[0] >= 3 && cells[1] >= 3 && cells[2] >= 3;
  const std::vector<StencilCell> stencil = stencil_of(cells, half);
  const double* x = particles.position.data();
  const double* r = particles.radius.data();
  const double half_length[3] = {0.5 * lengths[0], 0.5 * lengths[1], 0.5 * lengths[2]};
  const double cell_width[3] = {lengths[0] / cells[0], lengths[1] / cells[1],
                                lengths[2] / cells[2]};
  const double face_margin[3] = {1e-12 * lengths[0], 1e-12 * lengths[1], 1e-12 * lengths[2]};

  // Half list, built in parallel: each thread takes a contiguous block of particles and keeps
  // its pairs locally; blocks are then concatenated in particle order, so the list does not
  // depend on the number of threads.
  first_.assign(n + 1, 0);
  const int threads = n > kParallelMinimum ? omp_get_max_threads() : 1;
  local_partner_.resize(static_cast<std::size_t>(threads));
  local_image_.resize(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int team = omp_get_num_threads();
    const std::size_t begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(team);
    const std::size_t end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(team);
    // Moved out of the members for the loop: the threads' vector headers share a cache line
    // there, and every push_back would bounce it between the cores.
    std::vector<std::int32_t> my_partner = std::move(local_partner_[static_cast<std::size_t>(t)]);
    std::vector<std::uint8_t> my_image = std::move(local_image_[static_cast<std::size_t>(t)]);
    my_partner.clear();
    my_image.clear();
    for (std::size_t i = begin; i < end; ++i) {
      const int ci = cell_of_[i];
      const int c[3] = {ci / (cells[1] * cells[2]), (ci / cells[2]) % cells[1], ci % cells[2]};
      const std::size_t before = my_partner.size();
      const double xi[3] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
      // gap2[a][o + 1]: the squared distance along a from x_i to the face of its cell on the
      // side of offset o (0 for o = 0), less a margin for the round-off of the binning. Every
      // particle of the cell at offset o is at least that far along each axis, so a cell whose
      // summed gaps reach r_i + r_max + skin holds no partner of i and is not visited (half
      // stencils only). The list is the same, pair by pair in the same order; the build is
      // 1.08x faster at w = 3 (docs/performance.md).
      double gap2[3][3];
      for (int a = 0; a < 3; ++a) {
        const double below = std::max(0.0, xi[a] - c[a] * cell_width[a] - face_margin[a]);
        const double above = std::max(0.0, (c[a] + 1) * cell_width[a] - xi[a] - face_margin[a]);
        gap2[a][0] = below * below;
        gap2[a][1] = 0.0;
        gap2[a][2] = above * above;
      }
      const double reach_max = r[i] + max_radius + skin_;
      const double reach_max2 = reach_max * reach_max;
      for (const StencilCell& visit : stencil) {
        if (half && gap2[0][visit.offset[0] + 1] + gap2[1][visit.offset[1] + 1] +
                            gap2[2][visit.offset[2] + 1] >=
                        reach_max2)
          continue;
        int cv[3], image[3];
        for (int a = 0; a < 3; ++a) {
          const int unwrapped = c[a] + visit.offset[a];
          cv[a] = (unwrapped + cells[a]) % cells[a];
          // With at least three cells per axis a pair within reach (< one cell) is met only
          // through the adjacent cell, and its minimum image is the one the cell wrapped by:
          // the image is the cell's, not each candidate's (the same list, fewer branches).
          image[a] = unwrapped < 0 ? -1 : (unwrapped >= cells[a] ? 1 : 0);
        }
        const std::size_t cell =
            static_cast<std::size_t>((cv[0] * cells[1] + cv[1]) * cells[2] + cv[2]);
        const std::uint8_t code = static_cast<std::uint8_t>(image_code(image));
        const double shift[3] = {image[0] * lengths[0], image[1] * lengths[1],
                                 image[2] * lengths[2]};
        for (std::int32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const std::size_t j = static_cast<std::size_t>(cell_members_[k]);
          if (visit.own && j <= i) continue;
          if (half) {
            const double lx = xi[0] - x[3 * j] - shift[0];
            const double ly = xi[1] - x[3 * j + 1] - shift[1];
            const double lz = xi[2] - x[3 * j + 2] - shift[2];
            const double reach = r[i] + r[j] + skin_;
            if (lx * lx + ly * ly + lz * lz < reach * reach) {
              my_partner.push_back(static_cast<std::int32_t>(j));
              my_image.push_back(code);
            }
            continue;
          }
          // Fewer than three cells on an axis: a cell can be reached both ways, so the
          // minimum image is found per candidate (wrapped positions: |d| < L, n in {-1, 0, 1}).
          int nearest[3];
          double d2 = 0;
          for (int a = 0; a < 3; ++a) {
            const double d = xi[a] - x[3 * j + a];
            nearest[a] = d > half_length[a] ? 1 : (d < -half_length[a] ? -1 : 0);
            const double l = d - nearest[a] * lengths[a];
            d2 += l * l;
          }
          const double reach = r[i] + r[j] + skin_;
          if (d2 < reach * reach) {
            my_partner.push_back(static_cast<std::int32_t>(j));
            my_image.push_back(static_cast<std::uint8_t>(image_code(nearest)));
          }
        }
      }
      first_[i + 1] = static_cast<std::int32_t>(my_partner.size() - before);
    }
    local_partner_[static_cast<std::size_t>(t)] = std::move(my_partner);
    local_image_[static_cast<std::size_t>(t)] = std::move(my_image);
  }
  for (std::size_t i = 0; i < n; ++i) first_[i + 1] += first_[i];
  if (first_[n] < 0) throw Error("neighbour list: more than 2^31 pairs");
  partner_.resize(static_cast<std::size_t>(first_[n]));
  image_.resize(partner_.size());
  {
    std::size_t at = 0;
    for (int t = 0; t < threads; ++t) {
      const auto& lp = local_partner_[static_cast<std::size_t>(t)];
      const auto& li = local_image_[static_cast<std::size_t>(t)];
      std::copy(lp.begin(), lp.end(), partner_.begin() + static_cast<std::ptrdiff_t>(at));
      std::copy(li.begin(), li.end(), image_.begin() + static_cast<std::ptrdiff_t>(at));
      at += lp.size();
    }
  }
}

void NeighborList::transpose(std::size_t n) {
  partner_first_.assign(n + 1, 0);
  for (std::int32_t j : partner_) ++partner_first_[static_cast<std::size_t>(j) + 1];
  for (std::size_t j = 0; j < n; ++j) partner_first_[j + 1] += partner_first_[j];
  partner_pairs_.resize(partner_.size());
  fill_.assign(partner_first_.begin(), partner_first_.end() - 1);
  for (std::size_t k = 0; k < partner_.size(); ++k)
    partner_pairs_[static_cast<std::size_t>(fill_[partner_[k]]++)] = static_cast<std::int32_t>(k);
}

}  // namespace anisogran
