#include "engine/strain_path.hpp"

#include <cmath>
#include <string>

namespace anisogran {

StrainPath& StrainPath::then(const Vec3& rate, double duration) {
  if (!rate.allFinite()) throw Error("strain path: segment rate must be finite (1/s)");
  if (!(duration > 0) || !std::isfinite(duration))
    throw Error("strain path: segment duration " + std::to_string(duration) +
                " s; expected a finite positive duration");
  segments_.push_back({rate, duration});
  return *this;
}

StrainPath& StrainPath::then_until(const Vec3& rate, int axis, double strain_increment) {
  if (axis < 0 || axis > 2)
    throw Error("strain path: axis " + std::to_string(axis) + "; expected 0, 1 or 2");
  if (rate[axis] == 0 || strain_increment / rate[axis] <= 0)
    throw Error("strain path: strain increment " + std::to_string(strain_increment) + " on axis " +
                std::to_string(axis) + " cannot be reached with rate " +
                std::to_string(rate[axis]) + " 1/s");
  return then(rate, strain_increment / rate[axis]);
}

StrainPath& StrainPath::then_reversing(const Vec3& rate, double leg_duration, int legs) {
  if (legs < 1) throw Error("strain path: " + std::to_string(legs) + " legs; expected >= 1");
  for (int leg = 0; leg < legs; ++leg) then(leg % 2 == 0 ? rate : Vec3(-rate), leg_duration);
  return *this;
}

StrainPath StrainPath::undrained_shear(double strain_rate, double duration) {
  return StrainPath().then(strain_rate * Vec3(-1.0, 1.0, 0.0), duration);
}

StrainPath StrainPath::isotropic(double strain_rate, double duration) {
  return StrainPath().then(Vec3::Constant(strain_rate), duration);
}

double StrainPath::duration() const {
  double total = 0;
  for (const StrainSegment& segment : segments_) total += segment.duration;
  return total;
}

Vec3 StrainPath::strain(double t) const {
  Vec3 eps = Vec3::Zero();
  double start = 0;
  for (const StrainSegment& segment : segments_) {
    const double elapsed = t - start;
    if (elapsed <= 0) break;
    // rate * elapsed, evaluated fresh: opposite rates give exactly opposite strains.
    eps += segment.rate * std::fmin(elapsed, segment.duration);
    start += segment.duration;
  }
  return eps;
}

Vec3 StrainPath::rate(double t) const {
  double start = 0;
  for (const StrainSegment& segment : segments_) {
    if (t >= start && t < start + segment.duration) return segment.rate;
    start += segment.duration;
  }
  return Vec3::Zero();
}

}  // namespace anisogran
