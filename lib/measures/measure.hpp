// Every quantity of section 2 of the paper for one packing state and its contact list, and the
// one column layout in which all tools write them to a Series.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "anisogran/columns.hpp"
#include "core/state.hpp"
#include "measures/contact.hpp"
#include "measures/coordination.hpp"
#include "measures/invariants.hpp"
#include "scene/scene.hpp"

namespace anisogran {

struct Measurement {
  double time = 0;  // s
  std::int64_t step = 0;
  Vec3 box_lengths = Vec3::Zero();  // m
  double box_volume = 0;            // V, m^3
  Vec3 box_strain = Vec3::Zero();   // true strain per axis, compression positive
  double volumetric_strain = 0;  // eps_v = sum of the box strain (3 eps_iso), compression positive
  double deviatoric_strain = 0;  // eps_dev, Eq. (devQ) on diag(box strain) with Fsgn
  double mean_radius = 0;        // <r>, m
  double volume_fraction = 0;    // nu
  std::int64_t contact_pairs = 0;  // N_c
  Coordination coordination;       // N, M, M1..M4, N4, C, C*, C*_p, phi_r

  double stiffness_scale = 0;  // k*, the law's stress scale (k / (2 <r>) linear), Pa
  Mat3 stress = Mat3::Zero();  // sigma, Pa: the symmetric part of contact_stress
  // |skew(sigma)| = |sigma - sigma^T| / 2 (Frobenius) of contact_stress, Pa: zero without
  // tangential forces, the unbalanced contact torques per volume with them.
  double stress_antisymmetric_norm = 0;
  Vec3 stress_eigenvalues = Vec3::Zero();  // Pa, ascending
  double pressure = 0;                     // P = tr(sigma)/3, Pa
  double deviatoric_stress = 0;            // sigma_dev, Pa
  double scaled_pressure = 0;              // P* = P / k*
  double scaled_deviatoric_stress = 0;     // sigma*_dev = sigma_dev / k*
  double stress_ratio = 0;                 // s_dev = sigma*_dev / P* (0 when P* = 0)

  Mat3 fabric = Mat3::Zero();                          // F, Eq. (fabriceq)
  Vec3 fabric_eigenvalues = Vec3::Zero();              // ascending
  double isotropic_fabric = 0;                         // F_v = tr F
  double deviatoric_fabric = 0;                        // F_dev
  Mat3 orientation_fabric = Mat3::Zero();              // F^o, Eq. (scaledFabricdefn)
  Vec3 orientation_fabric_eigenvalues = Vec3::Zero();  // ascending
  double deviatoric_orientation_fabric = 0;            // F^o_dev
  Vec3 normalized_fabric_eigenvalues = Vec3::Zero();   // of F / tr F, Eq. (fabricrelation)
  double g3 = 0;                                       // F_v / (nu C), Eq. (Fveqn)

  double kinetic_energy = 0;        // J
  double elastic_energy = 0;        // J
  double mean_overlap = 0;          // m
  double max_overlap = 0;           // m
  double max_relative_overlap = 0;  // delta / min(r_i, r_j)
};

// All of the above from a state, its contacts (as found by the engine) and its scene (its law).
// reference_H0 orients the deviatoric magnitudes (Fsgn). Throws Error on an inconsistent state or
// contact list, and if any result is not finite.
Measurement measure(const PackingState& state, const ContactList& contacts, const Scene& scene,
                    const Mat3& reference_H0 = undrained_shear_reference());

// The columns (lib/core/columns.yaml: name, unit), in the order of measurement_row.
std::vector<Column> measurement_columns();
std::vector<double> measurement_row(const Measurement& measurement);

// "name = value [unit]" lines, names aligned, one per column.
std::string format_measurement(const Measurement& measurement);

}  // namespace anisogran
