// The contact law as a unit (after MercuryDPM's species, where a law's collision time,
// restitution and energy live with the law, and LAMMPS' granular sub-models, one class per
// model registered by name): everything the engine, the measures, the relaxation and the linear
// response need of a normal contact law is one small interface, NormalLaw. Each law is one final
// class in scene/laws/ (docs/contact_laws.md), listed once in scene/laws/registry.hpp; only the
// law's own files, that list and the Scene's default law name a concrete law.
#pragma once

#include <optional>
#include <string>

namespace anisogran {

// Reduced mass of a pair, kg: m' = m1 m2 / (m1 + m2) (m/2 for equal masses).
inline double reduced_mass(double mass_1, double mass_2) {
  return mass_1 * mass_2 / (mass_1 + mass_2);
}
// Effective radius of a pair, m: R' = r1 r2 / (r1 + r2) (r/2 for equal radii).
inline double effective_radius(double radius_1, double radius_2) {
  return radius_1 * radius_2 / (radius_1 + radius_2);
}

// The two spheres of one contact as a law sees them. The radii and masses are kept as given and
// the effective values derived on demand, so that in the force loop a law that needs neither
// (the linear spring-dashpot) costs no division.
struct ContactPair {
  double radius_i = 0, radius_j = 0;  // m
  double mass_i = 0, mass_j = 0;      // kg

  // Two particles of one radius and mass (the pair that sets the time step).
  static ContactPair equal(double radius, double mass) { return {radius, radius, mass, mass}; }
  double effective_radius() const { return anisogran::effective_radius(radius_i, radius_j); }
  double reduced_mass() const { return anisogran::reduced_mass(mass_i, mass_j); }
};

// A normal law as LAMMPS' pair granular writes it: `pair_coeff * * <normal> ... damping
// <damping>` (interchange/lammps.cpp puts the sub-models together).
struct LammpsNormalModel {
  std::string normal;   // e.g. "hooke k gamma"
  std::string damping;  // e.g. "velocity"
  // The constant damping prefactor gamma_n, kg/s, of `damping velocity`, which the tangential
  // linear_history's damping multiplies; none where the prefactor depends on the pair.
  std::optional<double> velocity_damping;
};

// A normal contact law: the force along n = l/|l| as a function of the overlap
// delta = r_i + r_j - |l| > 0 and its rate, positive repulsive. The elastic part depends on
// delta and R' only (a central pair potential), which is what the energy and the linear
// response need. Implementations are final, so that the force loop, instantiated for the
// concrete class, calls force() directly and inlines it.
class NormalLaw {
 public:
  virtual ~NormalLaw() = default;
  // The scene's contact.normal.law, e.g. "linear_spring_dashpot".
  virtual const char* name() const = 0;

  // f^n, N: elastic part plus dissipation, at overlap delta (m) > 0 and d(delta)/dt (m/s).
  virtual double force(double overlap, double overlap_rate, const ContactPair& pair) const = 0;
  // The elastic part f(delta), N: the force at rest.
  virtual double elastic_force(double overlap, double effective_radius) const = 0;
  // df/d(delta), N/m: the normal stiffness of the linear response.
  virtual double elastic_stiffness(double overlap, double effective_radius) const = 0;
  // U(delta) = integral of f from 0 to delta, J.
  virtual double elastic_energy(double overlap, double effective_radius) const = 0;
  // beta of f(delta) ~ delta^beta (1: linear; 3/2: Hertz): a packing's P* grows as
  // (strain from jamming)^beta, the form the calibration fits (model::BulkParameters).
  virtual double elastic_exponent() const = 0;

  // Duration of a head-on collision of the pair, s (for a law whose duration depends on the
  // impact speed, at the speed its parameters name). Throws Error if the pair never rebounds.
  virtual double contact_duration(const ContactPair& pair) const = 0;
  // Restitution coefficient of that collision: separation over approach speed.
  virtual double restitution_coefficient(const ContactPair& pair) const = 0;
  // That speed, m/s: the one the law's parameters name, or any (1 m/s) for a law whose collision
  // does not depend on it.
  virtual double collision_speed() const { return 1.0; }
  // The stress scale k*, Pa, of P* = P / k* and sigma*_dev = sigma_dev / k*, for particles of
  // mean radius <r> (m).
  virtual double stiffness_scale(double mean_radius) const = 0;
  // The law in LAMMPS (the LAMMPS export and the cross-checks); throws Error where LAMMPS has no
  // equivalent of these parameters.
  virtual LammpsNormalModel lammps_model() const = 0;
};

}  // namespace anisogran
