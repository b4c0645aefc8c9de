// Prescribed deformation of the periodic box: a sequence of segments, each a constant diagonal
// TRUE strain rate held for a duration (section 3 of the paper: isotropic compression and the
// undrained shear E_dot = eps_dot diag(-1, +1, 0)).
//
// Sign convention (the paper's): compression positive. Along axis a the strain rate is
// rate_a = d eps_a/dt and the box length follows L_a(t) = L_a(0) exp(-eps_a(t)), so a positive
// rate shortens the axis. The strain eps(t) is evaluated in closed form from the segment table
// (never summed step by step), so on an isochoric path (sum of rates zero) the volume
// L_x L_y L_z stays constant to round-off for any number of steps.
#pragma once

#include <vector>

#include "core/types.hpp"

namespace anisogran {

struct StrainSegment {
  Vec3 rate = Vec3::Zero();  // true strain rate per axis, 1/s, compression positive
  double duration = 0;       // s
};

class StrainPath {
 public:
  // No segments: the box is held fixed.
  StrainPath() = default;

  // Appends a segment of constant rate lasting `duration` seconds (> 0).
  StrainPath& then(const Vec3& rate, double duration);
  // Appends a segment of constant rate that lasts until the strain on `axis` has grown by
  // `strain_increment` (same sign as rate[axis], which must be non-zero).
  StrainPath& then_until(const Vec3& rate, int axis, double strain_increment);
  // Appends `legs` segments of `rate` and -`rate` alternately (rate first), each lasting
  // `leg_duration`: a strain-reversal (cyclic) path.
  StrainPath& then_reversing(const Vec3& rate, double leg_duration, int legs);

  // Undrained (isochoric) pure shear of the paper: rate = eps_dot diag(-1, +1, 0) for `duration`.
  static StrainPath undrained_shear(double strain_rate, double duration);
  // Isotropic compression (positive rate) or decompression: rate = eps_dot (1, 1, 1).
  static StrainPath isotropic(double strain_rate, double duration);

  const std::vector<StrainSegment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }
  double duration() const;  // s, sum of the segment durations

  // Strain accumulated since the start of the path at time t (s, clamped to [0, duration()]).
  Vec3 strain(double t) const;
  // Strain rate at time t: the rate of the segment containing t; zero after the path's end.
  Vec3 rate(double t) const;

 private:
  std::vector<StrainSegment> segments_;
};

}  // namespace anisogran
