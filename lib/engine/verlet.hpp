// The first half of the velocity-Verlet step (docs/engine.md, "Velocities"), one coordinate at a
// time: kick, predicted velocity, peculiar drift and affine map, and the non-affine displacement
// since the list build. One expression on a double (Simulation::step_once) or on a register of
// doubles, four coordinates per lane set (the cluster layout's, engine/cluster_pairs.hpp
// first_half_step_in_registers), so the two compute the same numbers.
#pragma once

#include <cstddef>

namespace anisogran {

// What the first half of a step reads and writes, particle arrays of 3 per particle (x, v,
// v_predicted, f, x_build) and 1 (inverse_mass), internal order.
struct FirstHalfStep {
  std::size_t particles;
  double half_dt, dt;  // s
  double scale[3];     // L(t + dt) / L(t) per axis
  double stretch[3];   // L(t + dt) / L(build) per axis
  double* x;
  double* v;
  double* v_predicted;
  const double* f;
  const double* inverse_mass;
  const double* x_build;
};

// One coordinate: v_p = v + dt f/m, v += dt/2 f/m, x = (x + dt v) s; returns u = x - D x_build.
template <class Value>
inline Value first_half_of_a_coordinate(const Value& f, const Value& inverse_mass, Value& v,
                                        Value& x, Value& v_predicted, const Value& half_dt,
                                        const Value& two, const Value& dt, const Value& scale,
                                        const Value& stretch, const Value& x_build) {
  const Value kick = half_dt * f * inverse_mass;
  v_predicted = v + two * kick;
  v = v + kick;
  x = (x + dt * v) * scale;
  return x - stretch * x_build;
}

// Particle i's first half step; returns |u_i|^2.
inline double first_half_step(const FirstHalfStep& step, std::size_t i) {
  // The arrays do not overlap (restrict: no reload of f after a store to v).
  double* __restrict x = step.x;
  double* __restrict v = step.v;
  double* __restrict v_predicted = step.v_predicted;
  const double* __restrict f = step.f;
  const double* __restrict x_build = step.x_build;
  double u2 = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    const std::size_t c = 3 * i + a;
    const double u = first_half_of_a_coordinate(f[c], step.inverse_mass[i], v[c], x[c],
                                                v_predicted[c], step.half_dt, 2.0, step.dt,
                                                step.scale[a], step.stretch[a], x_build[c]);
    u2 += u * u;
  }
  return u2;
}

}  // namespace anisogran
