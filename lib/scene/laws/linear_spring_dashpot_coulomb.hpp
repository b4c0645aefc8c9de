// Linear tangential spring-dashpot with a Coulomb limit, with history (Cundall & Strack 1979;
// LAMMPS pair granular `tangential linear_history`; docs/contact_laws.md, "Tangential law").
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "scene/tangential_law.hpp"

namespace YAML {
class Node;
}

namespace anisogran {

class SceneReader;

class LinearSpringDashpotCoulomb final : public TangentialLaw {
 public:
  static constexpr const char* kName = "linear_spring_dashpot_coulomb";
  // config/scenes/frictional.yaml's law: k_t = (2/7) k, gamma_t = (2/7) gamma of the paper's.
  static constexpr const char* kExample =
      "{law: linear_spring_dashpot_coulomb, stiffness: 2.857142857142857e7, "
      "damping: 0.2857142857142857, friction_coefficient: 0.3}";

  // Throws Error unless k_t > 0, gamma_t >= 0 and mu >= 0, all finite.
  LinearSpringDashpotCoulomb(double stiffness, double damping, double friction_coefficient);
  // The law of the mapping contact.tangential (keys law, stiffness, damping,
  // friction_coefficient); errors name the key.
  static std::shared_ptr<const TangentialLaw> parse(const SceneReader& reader,
                                                    const YAML::Node& tangential,
                                                    const std::string& key);

  const double stiffness;    // k_t, kg/s^2
  const double damping;      // gamma_t, kg/s
  const double coefficient;  // mu

  const char* name() const final { return kName; }
  double friction_coefficient() const final { return coefficient; }
  double elastic_stiffness() const final { return stiffness; }
  double elastic_energy(double stretch_squared) const final {
    return 0.5 * stiffness * stretch_squared;
  }
  // pi sqrt(m_t / k_t) (the undamped half period; damping only lengthens it).
  double contact_duration(const ContactPair& pair) const final;
  // `linear_history k_t x_gamma_t mu`: the dashpot as a multiple of the normal damping
  // prefactor, so only beside a normal law with a constant one when gamma_t > 0.
  std::string lammps_model(const LammpsNormalModel& normal) const final;

  // The tangential force on i, f_t = -k_t xi - gamma_t v_t, for the spring stretch `stretch`
  // (already on the tangent plane and advanced by this step's slip), the tangential relative
  // velocity v_t of the contact points and the normal force f^n. Sliding, |f_t| > mu |f^n|:
  // f_t is scaled onto the Coulomb limit and the stretch set to the one that gives it,
  // xi = -(f_t + gamma_t v_t) / k_t (as LAMMPS' linear_history), so that the spring holds
  // exactly the limit force when the slip reverses.
  void force(double stretch[3], const double slip_velocity[3], double normal_force,
             double out[3]) const {
    double magnitude2 = 0;
    for (int a = 0; a < 3; ++a) {
      out[a] = -stiffness * stretch[a] - damping * slip_velocity[a];
      magnitude2 += out[a] * out[a];
    }
    const double limit = coefficient * std::fabs(normal_force);
    if (magnitude2 <= limit * limit) return;  // sticking
    const double scale = limit / std::sqrt(magnitude2);
    for (int a = 0; a < 3; ++a) {
      out[a] *= scale;
      stretch[a] = -(out[a] + damping * slip_velocity[a]) / stiffness;
    }
  }
};

}  // namespace anisogran
