// Hertz's normal law with the viscous damping of Tsuji, Tanaka & Ishida (1992), the damping
// coefficient chosen from a restitution coefficient (docs/contact_laws.md):
//   f^n = k_n delta^(3/2) + alpha sqrt(m' k_n) delta^(1/4) d(delta)/dt,   k_n = (4/3) E* sqrt(R'),
// with E* = E / (2 (1 - nu^2)) for two spheres of one material, R' and m' the pair's effective
// radius and reduced mass. With this damping the restitution coefficient depends on alpha only
// (not on the impact speed, the masses or the radii); the contact duration scales as v^(-1/5).
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "scene/head_on_collision.hpp"
#include "scene/normal_law.hpp"

namespace YAML {
class Node;
}

namespace anisogran {

class SceneReader;

// The head-on collision of the law in its own units: with t = T tau, delta = v T xi,
// T = (m'/k_n)^(2/5) v^(-1/5) for impact speed v, the overlap obeys
//   xi'' = -xi^(3/2) - alpha xi^(1/4) xi',   xi(0) = 0, xi'(0) = 1,
// whatever the pair and the speed. Integrated (RK4, 2e-4 tau per step) until xi returns to 0.
// Its duration is tau_c (3.21807 for alpha = 0), its restitution -xi'(tau_c) (1 for alpha = 0).
// Throws Error unless 0 <= alpha, or if the spheres do not separate (alpha too large).
HeadOnCollision scaled_hertz_collision(double damping_ratio);
// The alpha whose collision has restitution coefficient e (bisection on the integrated
// collision, to 1e-12 relative): Tsuji's curve alpha(e). Throws Error unless 0.05 <= e <= 1.
double tsuji_damping_ratio(double restitution);

class HertzTsuji final : public NormalLaw {
 public:
  static constexpr const char* kName = "hertz";
  // config/scenes/hertz.yaml's law: k = 1e8 N/m for the average pair at 1 % overlap.
  static constexpr const char* kExample =
      "{law: hertz, youngs_modulus: 1.36e12, poisson_ratio: 0.2, restitution_coefficient: 0.9, "
      "impact_speed: 635.0}";

  // E (Pa) > 0, -1 < nu < 1/2, e in [0.05, 1] and the impact speed (m/s) > 0 at which the
  // contact duration is reported and sets the time step; throws Error otherwise.
  HertzTsuji(double youngs_modulus, double poisson_ratio, double restitution, double impact_speed);
  // The law of the mapping contact.normal (keys law, youngs_modulus, poisson_ratio,
  // restitution_coefficient, impact_speed); errors name the key.
  static std::shared_ptr<const NormalLaw> parse(const SceneReader& reader, const YAML::Node& normal,
                                                const std::string& key);

  const double youngs_modulus;                                       // E, Pa
  const double poisson_ratio;                                        // nu
  const double restitution;                                          // e
  const double impact_speed;                                         // v, m/s
  double effective_modulus() const { return 0.75 * hertz_factor_; }  // E*, Pa
  double damping_ratio() const { return damping_ratio_; }            // alpha = alpha(e)

  const char* name() const final { return kName; }

  // f^n = s delta + alpha sqrt(m' s) d(delta)/dt with the secant stiffness s = k_n delta^(1/2),
  // since sqrt(m' k_n) delta^(1/4) = sqrt(m' s). Not clipped near separation, like the linear
  // law: alpha(e) is the solution of this unclipped law.
  double force(double overlap, double overlap_rate, const ContactPair& pair) const final {
    const double secant = secant_stiffness(overlap, pair.effective_radius());
    return secant * overlap +
           damping_ratio_ * std::sqrt(pair.reduced_mass() * secant) * overlap_rate;
  }
  // f = k_n delta^(3/2).
  double elastic_force(double overlap, double effective_radius) const final {
    return secant_stiffness(overlap, effective_radius) * overlap;
  }
  // df/d(delta) = (3/2) k_n delta^(1/2).
  double elastic_stiffness(double overlap, double effective_radius) const final {
    return 1.5 * secant_stiffness(overlap, effective_radius);
  }
  // U = (2/5) k_n delta^(5/2).
  double elastic_energy(double overlap, double effective_radius) const final {
    return 0.4 * secant_stiffness(overlap, effective_radius) * overlap * overlap;
  }
  // f ~ delta^(3/2).
  double elastic_exponent() const final { return 1.5; }
  // t_c = tau_c(alpha) (m'/k_n)^(2/5) v^(-1/5) at the law's impact speed ...
  double contact_duration(const ContactPair& pair) const final {
    return contact_duration_at(pair, impact_speed);
  }
  // ... or at another one (m/s).
  double contact_duration_at(const ContactPair& pair, double speed) const;
  // e, for every pair and speed.
  double restitution_coefficient(const ContactPair& /*pair*/) const final { return restitution; }
  double collision_speed() const final { return impact_speed; }
  // k* = E*: the stress scale of a Hertzian packing (P / E* ~ (delta/R)^(3/2)).
  double stiffness_scale(double mean_radius) const final;
  // `hertz/material E e_L nu` with `damping tsuji`, e_L chosen so that LAMMPS' alpha is ours.
  LammpsNormalModel lammps_model() const final;

 private:
  // s = f / delta = (4/3) E* sqrt(R' delta), N/m.
  double secant_stiffness(double overlap, double effective_radius) const {
    return hertz_factor_ * std::sqrt(effective_radius * overlap);
  }

  double hertz_factor_;     // (4/3) E*, Pa
  double damping_ratio_;    // alpha
  double scaled_duration_;  // tau_c(alpha)
};

}  // namespace anisogran
