#include "measures/measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "measures/energy.hpp"
#include "measures/fabric.hpp"
#include "measures/packing.hpp"
#include "measures/stress.hpp"

namespace anisogran {

namespace {

struct Column {
  std::string name;
  std::string unit;
  std::function<double(const Measurement&)> value;
};

// The one table behind measurement_columns, measurement_row and format_measurement, so that
// names, units and values cannot drift apart.
std::vector<Column> build_columns() {
  std::vector<Column> table;
  const auto add = [&table](std::string name, std::string unit,
                            std::function<double(const Measurement&)> value) {
    table.push_back({std::move(name), std::move(unit), std::move(value)});
  };
  const auto count = [](std::int64_t n) { return static_cast<double>(n); };
  const char* const axes[3] = {"x", "y", "z"};
  // Components of a symmetric tensor in the order xx, yy, zz, xy, yz, zx.
  const auto add_tensor = [&add](const std::string& prefix, const std::string& unit,
                                 Mat3 Measurement::*tensor) {
    const char* const names[6] = {"xx", "yy", "zz", "xy", "yz", "zx"};
    const int rows[6] = {0, 1, 2, 0, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 0};
    for (int k = 0; k < 6; ++k)
      add(prefix + "_" + names[k], unit,
          [tensor, r = rows[k], c = cols[k]](const Measurement& m) { return (m.*tensor)(r, c); });
  };
  const auto add_eigenvalues = [&add](const std::string& prefix, const std::string& unit,
                                      Vec3 Measurement::*eigenvalues) {
    for (int k = 0; k < 3; ++k)
      add(prefix + "_eigenvalue_" + std::to_string(k + 1), unit,
          [eigenvalues, k](const Measurement& m) { return (m.*eigenvalues)[k]; });
  };

  add("time", "s", [](const Measurement& m) { return m.time; });
  add("step", "1", [count](const Measurement& m) { return count(m.step); });
  for (int a = 0; a < 3; ++a)
    add(std::string("box_length_") + axes[a], "m",
        [a](const Measurement& m) { return m.box_lengths[a]; });
  add("box_volume", "m^3", [](const Measurement& m) { return m.box_volume; });
  for (int a = 0; a < 3; ++a)
    add(std::string("box_strain_") + axes[a], "1",
        [a](const Measurement& m) { return m.box_strain[a]; });
  add("volumetric_strain", "1", [](const Measurement& m) { return m.volumetric_strain; });
  add("deviatoric_strain", "1", [](const Measurement& m) { return m.deviatoric_strain; });
  add("mean_radius", "m", [](const Measurement& m) { return m.mean_radius; });
  add("volume_fraction", "1", [](const Measurement& m) { return m.volume_fraction; });

  add("particles", "1", [count](const Measurement& m) { return count(m.coordination.particles); });
  add("contacts", "1", [count](const Measurement& m) { return count(m.coordination.contacts); });
  add("contact_pairs", "1", [count](const Measurement& m) { return count(m.contact_pairs); });
  add("contacts_m1", "1",
      [count](const Measurement& m) { return count(m.coordination.contacts_of_one); });
  add("contacts_m2", "1",
      [count](const Measurement& m) { return count(m.coordination.contacts_of_two); });
  add("contacts_m3", "1",
      [count](const Measurement& m) { return count(m.coordination.contacts_of_three); });
  add("particles_n4", "1",
      [count](const Measurement& m) { return count(m.coordination.non_rattlers); });
  add("contacts_m4", "1",
      [count](const Measurement& m) { return count(m.coordination.contacts_of_non_rattlers); });
  add("contacts_m4p", "1",
      [count](const Measurement& m) { return count(m.coordination.reduced_contacts); });
  add("coordination_number", "1",
      [](const Measurement& m) { return m.coordination.coordination_number; });
  add("corrected_coordination_number", "1",
      [](const Measurement& m) { return m.coordination.corrected_coordination_number; });
  add("reduced_coordination_number", "1",
      [](const Measurement& m) { return m.coordination.reduced_coordination_number; });
  add("rattler_fraction", "1",
      [](const Measurement& m) { return m.coordination.rattler_fraction; });

  add("stiffness_scale", "Pa", [](const Measurement& m) { return m.stiffness_scale; });
  add_tensor("stress", "Pa", &Measurement::stress);
  add_eigenvalues("stress", "Pa", &Measurement::stress_eigenvalues);
  add("stress_antisymmetric_norm", "Pa",
      [](const Measurement& m) { return m.stress_antisymmetric_norm; });
  add("pressure", "Pa", [](const Measurement& m) { return m.pressure; });
  add("deviatoric_stress", "Pa", [](const Measurement& m) { return m.deviatoric_stress; });
  add("scaled_pressure", "1", [](const Measurement& m) { return m.scaled_pressure; });
  add("scaled_deviatoric_stress", "1",
      [](const Measurement& m) { return m.scaled_deviatoric_stress; });
  add("stress_ratio", "1", [](const Measurement& m) { return m.stress_ratio; });

  add_tensor("fabric", "1", &Measurement::fabric);
  add_eigenvalues("fabric", "1", &Measurement::fabric_eigenvalues);
  add("isotropic_fabric", "1", [](const Measurement& m) { return m.isotropic_fabric; });
  add("deviatoric_fabric", "1", [](const Measurement& m) { return m.deviatoric_fabric; });
  add_tensor("orientation_fabric", "1", &Measurement::orientation_fabric);
  add_eigenvalues("orientation_fabric", "1", &Measurement::orientation_fabric_eigenvalues);
  add("deviatoric_orientation_fabric", "1",
      [](const Measurement& m) { return m.deviatoric_orientation_fabric; });
  add_eigenvalues("normalized_fabric", "1", &Measurement::normalized_fabric_eigenvalues);
  add("g3", "1", [](const Measurement& m) { return m.g3; });

  add("kinetic_energy", "J", [](const Measurement& m) { return m.kinetic_energy; });
  add("elastic_energy", "J", [](const Measurement& m) { return m.elastic_energy; });
  add("mean_overlap", "m", [](const Measurement& m) { return m.mean_overlap; });
  add("max_overlap", "m", [](const Measurement& m) { return m.max_overlap; });
  add("max_relative_overlap", "1", [](const Measurement& m) { return m.max_relative_overlap; });
  return table;
}

const std::vector<Column>& columns() {
  static const std::vector<Column> table = build_columns();
  return table;
}

}  // namespace

Measurement measure(const PackingState& state, const ContactList& contacts, const Scene& scene,
                    const Mat3& reference_H0) {
  const Particles& particles = state.particles;
  Measurement m;
  m.time = state.time;
  m.step = state.step;
  m.box_lengths = state.box.lengths;
  m.box_volume = state.box.volume();
  m.box_strain = state.box.strain;
  m.volumetric_strain = state.box.strain.sum();
  m.deviatoric_strain = deviatoric_magnitude(Mat3(state.box.strain.asDiagonal()), reference_H0);
  m.volume_fraction = volume_fraction(particles, state.box);  // checks N >= 1 and V > 0
  m.mean_radius = mean_radius(particles);

  m.contact_pairs = static_cast<std::int64_t>(contacts.size());
  m.coordination = coordination(contacts_per_particle(particles.size(), contacts));

  m.stiffness_scale = stiffness_scale(*scene.normal, m.mean_radius);
  const Mat3 full_stress = contact_stress(contacts, m.box_volume);
  // (s + s^T)/2 is s to the bit when s is symmetric (frictionless): 2 a / 2 = a exactly.
  m.stress = 0.5 * (full_stress + full_stress.transpose());
  m.stress_antisymmetric_norm = (0.5 * (full_stress - full_stress.transpose())).norm();
  m.stress_eigenvalues = sorted_eigenvalues(m.stress);
  m.pressure = isotropic_part(m.stress);
  m.deviatoric_stress = deviatoric_magnitude(m.stress, reference_H0);
  m.scaled_pressure = m.pressure / m.stiffness_scale;
  m.scaled_deviatoric_stress = m.deviatoric_stress / m.stiffness_scale;
  m.stress_ratio = m.scaled_pressure != 0.0 ? m.scaled_deviatoric_stress / m.scaled_pressure : 0.0;

  m.fabric = fabric_tensor(particles, contacts, m.box_volume);
  m.fabric_eigenvalues = sorted_eigenvalues(m.fabric);
  m.isotropic_fabric = m.fabric.trace();
  m.deviatoric_fabric = deviatoric_magnitude(m.fabric, reference_H0);
  m.orientation_fabric = orientation_fabric(contacts);
  m.orientation_fabric_eigenvalues = sorted_eigenvalues(m.orientation_fabric);
  m.deviatoric_orientation_fabric = deviatoric_magnitude(m.orientation_fabric, reference_H0);
  m.normalized_fabric_eigenvalues = sorted_eigenvalues(normalized_fabric(m.fabric));
  m.g3 = g3_factor(m.isotropic_fabric, m.volume_fraction, m.coordination.coordination_number);

  m.kinetic_energy = kinetic_energy(particles);
  m.elastic_energy = elastic_energy(contacts, state.particles.radius, *scene.normal);
  const OverlapStatistics overlaps = overlap_statistics(particles, contacts);
  m.mean_overlap = overlaps.mean_overlap;
  m.max_overlap = overlaps.max_overlap;
  m.max_relative_overlap = overlaps.max_relative_overlap;

  for (const Column& column : columns()) {
    const double value = column.value(m);
    if (!std::isfinite(value))
      throw Error("measure: " + column.name + " = " + std::to_string(value) + " at step " +
                  std::to_string(state.step) + "; expected a finite value (check radii, masses " +
                  "and velocities of the state)");
  }
  return m;
}

std::vector<std::pair<std::string, std::string>> measurement_columns() {
  std::vector<std::pair<std::string, std::string>> result;
  result.reserve(columns().size());
  for (const Column& column : columns()) result.emplace_back(column.name, column.unit);
  return result;
}

std::vector<double> measurement_row(const Measurement& measurement) {
  std::vector<double> row;
  row.reserve(columns().size());
  for (const Column& column : columns()) row.push_back(column.value(measurement));
  return row;
}

std::string format_measurement(const Measurement& measurement) {
  std::size_t width = 0;
  for (const Column& column : columns()) width = std::max(width, column.name.size());
  std::ostringstream text;
  for (const Column& column : columns()) {
    char value[32];
    std::snprintf(value, sizeof value, "%.10g", column.value(measurement));
    text << column.name << std::string(width - column.name.size(), ' ') << " = " << value << " ["
         << column.unit << "]\n";
  }
  return text.str();
}

}  // namespace anisogran
