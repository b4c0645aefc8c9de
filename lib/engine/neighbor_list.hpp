// Neighbour search: a cell list feeding a Verlet (half) list with a skin.
//
// Cells: the box is cut into n_a = floor(L_a / range) cells per axis (range = 2 r_max + skin,
// the largest interaction range), chosen per axis so that a box sheared to a large aspect ratio
// keeps cubic-ish cells; polydispersity enters only through r_max. Each pair enters the list
// once, as particle i with partner j, when |l| < r_i + r_j + skin, with l = x_i - x_j - n L
// through the nearest periodic image n (stored per pair as a code, so the force loop never
// rounds).
//
// Validity under a deforming box: with D = diag(L / L_build) and u the non-affine displacement
// of each particle since the build (u_i = x_i - D x_i,build), a pair outside the list obeys
// |l| >= d_min (R + skin) - 2 u_max with d_min = min_a D_aa and R = r_i + r_j <= 2 r_max. So no
// contact can be missed while 2 u_max + (1 - d_min)(2 r_max + skin) < skin: the affine stretch
// and the particles' own motion both use up the skin.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "engine/particle_arrays.hpp"
#include "engine/saved_fields.hpp"

namespace anisogran {

class NeighborList {
 public:
  // The image code of a pair within the box, whose shift is zero (image_shifts).
  static constexpr std::uint8_t kNoImage = 13;

  explicit NeighborList(double skin);

  // Wraps the positions into [0, L), sorts the particles into cells (permuting `particles`
  // into cell order when `reorder`, for memory locality) and builds the half list. Throws Error
  // if a box length is not larger than twice the interaction range.
  void build(ParticleArrays& particles, const Vec3& lengths, bool reorder);

  // False once a contact could have been missed (see the criterion above);
  // max_displacement_squared is max_i |u_i|^2 for the current lengths.
  bool valid(double max_displacement_squared, const Vec3& lengths) const;

  double skin() const { return skin_; }
  double range() const { return range_; }  // 2 r_max + skin, m
  std::int64_t builds() const { return builds_; }
  // A number that no other build or restore of any list in this process has had: what a layout
  // made from the list (engine/cluster_pairs.hpp) compares to know it is still this list's (the
  // build count does not: a restored earlier list may have the count of a later build).
  std::uint64_t revision() const { return revision_; }
  const Vec3& reference_lengths() const { return reference_lengths_; }
  // Positions at the build, 3N, m (in the internal order after the build).
  const std::vector<double>& reference_position() const { return reference_position_; }

  // Pairs of particle i: [first[i], first[i+1]) index partner / image. A pair is listed at one
  // of its particles only (a half list); i may be larger or smaller than its partner.
  const std::vector<std::int32_t>& first() const { return first_; }
  const std::vector<std::int32_t>& partner() const { return partner_; }
  const std::vector<std::uint8_t>& image() const { return image_; }
  std::size_t pair_count() const { return partner_.size(); }
  // Pairs in which particle j is the partner: [partner_first[j], partner_first[j+1]) index
  // partner_pairs, in increasing pair order (a fixed order: forces sum identically on any
  // number of threads).
  const std::vector<std::int32_t>& partner_first() const { return partner_first_; }
  const std::vector<std::int32_t>& partner_pairs() const { return partner_pairs_; }

  // Shift n L of every image code for the current lengths: l = x_i - x_j - shift[3 code + a].
  static std::array<double, 81> image_shifts(const Vec3& lengths);

  // Everything a run needs to continue with this list bit for bit (a checkpoint,
  // engine/simulation.hpp): the pairs in their order and the build's reference. The cell list
  // is not part of it; the next build makes it afresh.
  struct Saved {
    double range = 0;
    std::int64_t builds = 0;
    Vec3 reference_lengths = Vec3::Ones();
    std::vector<double> reference_position;
    std::vector<std::int32_t> first, partner, partner_first, partner_pairs;
    std::vector<std::uint8_t> image;

    // Every member, once (engine/saved_fields.hpp).
    template <class Self, class Visit>
    static void visit_fields(Self& self, Visit&& visit) {
      visit("range", self.range);
      visit("builds", self.builds);
      visit("reference_lengths", self.reference_lengths);
      visit("reference_position", self.reference_position, {.three_per_particle = true});
      visit("first", self.first);
      visit("partner", self.partner);
      visit("partner_first", self.partner_first);
      visit("partner_pairs", self.partner_pairs);
      visit("image", self.image);
    }
  };
  Saved saved() const;
  // Throws Error if the arrays do not fit `particle_count` particles.
  void restore(const Saved& saved, std::size_t particle_count);

 private:
  // The phases of build(): the particles wrapped and sorted into the cells (counting sort by
  // cell index, x slowest; permuted into cell order when `reorder`), ...
  void sort_into_cells(ParticleArrays& particles, const Vec3& lengths, std::array<int, 3> cells,
                       bool reorder);
  // ... the half list of the sorted particles, in parallel (first, partner, image), ...
  void find_pairs(const ParticleArrays& particles, const Vec3& lengths, std::array<int, 3> cells,
                  double max_radius);
  // ... and the transposed list of its n particles: for each j the pairs naming it as partner, in
  // increasing pair order (partner_first, partner_pairs).
  void transpose(std::size_t n);

  static std::uint64_t next_revision();

  double skin_;
  double range_ = 0;
  std::int64_t builds_ = 0;
  std::uint64_t revision_ = 0;  // 0: never built
  Vec3 reference_lengths_ = Vec3::Ones();
  std::vector<double> reference_position_;
  std::vector<std::int32_t> first_, partner_;
  std::vector<std::uint8_t> image_;
  std::vector<std::int32_t> partner_first_, partner_pairs_;
  // Cell list of the last build.
  std::vector<std::int32_t> cell_start_, cell_members_, cell_of_;
  // Scratch of build(), kept so that a build reuses its memory: fill positions of the counting
  // sorts, and each thread's pairs before they are concatenated.
  std::vector<std::int32_t> fill_;
  std::vector<std::vector<std::int32_t>> local_partner_;
  std::vector<std::vector<std::uint8_t>> local_image_;
};

}  // namespace anisogran
