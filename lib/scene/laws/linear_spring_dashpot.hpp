// The paper's normal law, Eq. (contactmodel): the linear spring-dashpot (docs/contact_laws.md).
#pragma once

#include <memory>
#include <string>

#include "scene/normal_law.hpp"

namespace YAML {
class Node;
}

namespace anisogran {

class SceneReader;

class LinearSpringDashpot final : public NormalLaw {
 public:
  static constexpr const char* kName = "linear_spring_dashpot";
  // The paper's law (config/scenes/paper.yaml).
  static constexpr const char* kExample =
      "{law: linear_spring_dashpot, stiffness: 1.0e8, damping: 1.0}";

  // Throws Error unless k > 0 and gamma >= 0, both finite.
  LinearSpringDashpot(double stiffness, double damping);
  // The law of the mapping contact.normal (keys law, stiffness, damping); errors name the key.
  static std::shared_ptr<const NormalLaw> parse(const SceneReader& reader, const YAML::Node& normal,
                                                const std::string& key);

  const double stiffness;  // k, kg/s^2
  const double damping;    // gamma, kg/s

  const char* name() const final { return kName; }

  // Eq. (contactmodel): f^n = k delta + gamma d(delta)/dt, N, positive repulsive; d(delta)/dt
  // from the full relative velocity (peculiar + affine streaming of the deforming box, see
  // engine/simulation.hpp). The tensile dashpot force near separation is NOT clipped: the paper's
  // restitution coefficient e = exp(-gamma t_c / (2 m')) is the solution of this unclipped law.
  double force(double overlap, double overlap_rate, const ContactPair& /*pair*/) const final {
    return force_of(overlap, overlap_rate);
  }
  // The same on a double or on a SIMD register of doubles, one pair per lane (its lane form,
  // for the cluster kernel, engine/cluster_kernel.hpp): one expression for both.
  template <class Value>
  Value force_of(const Value& overlap, const Value& overlap_rate) const {
    return stiffness * overlap + damping * overlap_rate;
  }
  // The spring alone: f = k delta.
  double elastic_force(double overlap, double /*effective_radius*/) const final {
    return stiffness * overlap;
  }
  double elastic_stiffness(double /*overlap*/, double /*effective_radius*/) const final {
    return stiffness;
  }
  // U = k delta^2 / 2 (the dashpot stores none).
  double elastic_energy(double overlap, double /*effective_radius*/) const final {
    return 0.5 * stiffness * overlap * overlap;
  }
  // f ~ delta.
  double elastic_exponent() const final { return 1.0; }
  // Paper section 2, after Eq. (contactmodel): t_c = pi / sqrt(k/m' - (gamma/(2 m'))^2). Throws
  // Error for an overdamped pair (k/m' <= (gamma/(2 m'))^2), which never rebounds.
  double contact_duration(const ContactPair& pair) const final;
  // e = exp(-gamma t_c / (2 m')).
  double restitution_coefficient(const ContactPair& pair) const final;
  // k* = k / (2 <r>).
  double stiffness_scale(double mean_radius) const final;
  // `hooke k gamma` with `damping velocity` (f^n = k delta + gamma d(delta)/dt).
  LammpsNormalModel lammps_model() const final;
};

}  // namespace anisogran
