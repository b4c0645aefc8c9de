// A head-on collision of two spheres under a normal contact law, integrated numerically: the
// contact duration and restitution coefficient of a law without a closed form (Hertz with
// Tsuji's damping), and an independent check of those with one.
#pragma once

#include <optional>

namespace anisogran {

struct HeadOnCollision {
  double duration = 0;     // time from first touch until the overlap returns to 0
  double restitution = 0;  // separation speed / approach speed
};

// The overlap x obeys x'' = acceleration(x, x') from x = 0, x' = 1 (a unit approach speed):
// classical RK4 with a fixed `step` until x returns to 0, located by linear interpolation within
// the last step. Nothing if the spheres are still in contact at time `longest`.
template <class Acceleration>
std::optional<HeadOnCollision> integrate_head_on_collision(const Acceleration& acceleration,
                                                           double step, double longest) {
  const double h = step;
  double x = 0.0, v = 1.0, t = 0.0;
  while (t < longest) {
    const double k1x = v, k1v = acceleration(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, k2x);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, k3x);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, k4x);
    const double x_next = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_next = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (t > 0.0 && x_next <= 0.0) {  // the overlap ends inside this step
      const double fraction = x / (x - x_next);
      return HeadOnCollision{t + fraction * h, -(v + fraction * (v_next - v))};
    }
    x = x_next;
    v = v_next;
    t += h;
  }
  return std::nullopt;
}

}  // namespace anisogran
