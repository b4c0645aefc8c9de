#include "measures/measure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string_view>

#include "measures/energy.hpp"
#include "measures/fabric.hpp"
#include "measures/packing.hpp"
#include "measures/stress.hpp"

namespace anisogran {

namespace {

// A column of the registry (lib/core/columns.yaml) and its value in a measurement.
struct Field {
  Column column;
  std::function<double(const Measurement&)> value;
};

// The one table behind measurement_columns, measurement_row and format_measurement, so that
// names, units and values cannot drift apart.
std::vector<Field> build_fields() {
  std::vector<Field> table;
  const auto add = [&table](const Column& c, std::function<double(const Measurement&)> value) {
    table.push_back({c, std::move(value)});
  };
  const auto count = [](std::int64_t n) { return static_cast<double>(n); };
  // Components of a symmetric tensor in the order xx, yy, zz, xy, yz, zx.
  const auto add_tensor = [&add](const std::array<Column, 6>& components,
                                 Mat3 Measurement::*tensor) {
    const int rows[6] = {0, 1, 2, 0, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 0};
    for (int k = 0; k < 6; ++k)
      add(components[k],
          [tensor, r = rows[k], c = cols[k]](const Measurement& m) { return (m.*tensor)(r, c); });
  };
  const auto add_eigenvalues = [&add](const std::array<Column, 3>& eigenvalues,
                                      Vec3 Measurement::*values) {
    for (int k = 0; k < 3; ++k)
      add(eigenvalues[k], [values, k](const Measurement& m) { return (m.*values)[k]; });
  };
  const auto add_axes = [&add](const std::array<Column, 3>& axes, Vec3 Measurement::*values) {
    for (int a = 0; a < 3; ++a)
      add(axes[a], [values, a](const Measurement& m) { return (m.*values)[a]; });
  };

  add(column::time, [](const Measurement& m) { return m.time; });
  add(column::step, [count](const Measurement& m) { return count(m.step); });
  add_axes({column::box_length_x, column::box_length_y, column::box_length_z},
           &Measurement::box_lengths);
  add(column::box_volume, [](const Measurement& m) { return m.box_volume; });
  add_axes({column::box_strain_x, column::box_strain_y, column::box_strain_z},
           &Measurement::box_strain);
  add(column::volumetric_strain, [](const Measurement& m) { return m.volumetric_strain; });
  add(column::deviatoric_strain, [](const Measurement& m) { return m.deviatoric_strain; });
  add(column::mean_radius, [](const Measurement& m) { return m.mean_radius; });
  add(column::volume_fraction, [](const Measurement& m) { return m.volume_fraction; });

  add(column::particles, [count](const Measurement& m) { return count(m.coordination.particles); });
  add(column::contacts, [count](const Measurement& m) { return count(m.coordination.contacts); });
  add(column::contact_pairs, [count](const Measurement& m) { return count(m.contact_pairs); });
  add(column::contacts_m1,
      [count](const Measurement& m) { return count(m.coordination.contacts_of_one); });
  add(column::contacts_m2,
      [count](const Measurement& m) { return count(m.coordination.contacts_of_two); });
  add(column::contacts_m3,
      [count](const Measurement& m) { return count(m.coordination.contacts_of_three); });
  add(column::particles_n4,
      [count](const Measurement& m) { return count(m.coordination.non_rattlers); });
  add(column::contacts_m4,
      [count](const Measurement& m) { return count(m.coordination.contacts_of_non_rattlers); });
  add(column::contacts_m4p,
      [count](const Measurement& m) { return count(m.coordination.reduced_contacts); });
  add(column::coordination_number,
      [](const Measurement& m) { return m.coordination.coordination_number; });
  add(column::corrected_coordination_number,
      [](const Measurement& m) { return m.coordination.corrected_coordination_number; });
  add(column::reduced_coordination_number,
      [](const Measurement& m) { return m.coordination.reduced_coordination_number; });
  add(column::rattler_fraction,
      [](const Measurement& m) { return m.coordination.rattler_fraction; });

  add(column::stiffness_scale, [](const Measurement& m) { return m.stiffness_scale; });
  add_tensor({column::stress_xx, column::stress_yy, column::stress_zz, column::stress_xy,
              column::stress_yz, column::stress_zx},
             &Measurement::stress);
  add_eigenvalues(
      {column::stress_eigenvalue_1, column::stress_eigenvalue_2, column::stress_eigenvalue_3},
      &Measurement::stress_eigenvalues);
  add(column::stress_antisymmetric_norm,
      [](const Measurement& m) { return m.stress_antisymmetric_norm; });
  add(column::pressure, [](const Measurement& m) { return m.pressure; });
  add(column::deviatoric_stress, [](const Measurement& m) { return m.deviatoric_stress; });
  add(column::scaled_pressure, [](const Measurement& m) { return m.scaled_pressure; });
  add(column::scaled_deviatoric_stress,
      [](const Measurement& m) { return m.scaled_deviatoric_stress; });
  add(column::stress_ratio, [](const Measurement& m) { return m.stress_ratio; });

  add_tensor({column::fabric_xx, column::fabric_yy, column::fabric_zz, column::fabric_xy,
              column::fabric_yz, column::fabric_zx},
             &Measurement::fabric);
  add_eigenvalues(
      {column::fabric_eigenvalue_1, column::fabric_eigenvalue_2, column::fabric_eigenvalue_3},
      &Measurement::fabric_eigenvalues);
  add(column::isotropic_fabric, [](const Measurement& m) { return m.isotropic_fabric; });
  add(column::deviatoric_fabric, [](const Measurement& m) { return m.deviatoric_fabric; });
  add_tensor(
      {column::orientation_fabric_xx, column::orientation_fabric_yy, column::orientation_fabric_zz,
       column::orientation_fabric_xy, column::orientation_fabric_yz, column::orientation_fabric_zx},
      &Measurement::orientation_fabric);
  add_eigenvalues({column::orientation_fabric_eigenvalue_1, column::orientation_fabric_eigenvalue_2,
                   column::orientation_fabric_eigenvalue_3},
                  &Measurement::orientation_fabric_eigenvalues);
  add(column::deviatoric_orientation_fabric,
      [](const Measurement& m) { return m.deviatoric_orientation_fabric; });
  add_eigenvalues({column::normalized_fabric_eigenvalue_1, column::normalized_fabric_eigenvalue_2,
                   column::normalized_fabric_eigenvalue_3},
                  &Measurement::normalized_fabric_eigenvalues);
  add(column::g3, [](const Measurement& m) { return m.g3; });

  add(column::kinetic_energy, [](const Measurement& m) { return m.kinetic_energy; });
  add(column::elastic_energy, [](const Measurement& m) { return m.elastic_energy; });
  add(column::mean_overlap, [](const Measurement& m) { return m.mean_overlap; });
  add(column::max_overlap, [](const Measurement& m) { return m.max_overlap; });
  add(column::max_relative_overlap, [](const Measurement& m) { return m.max_relative_overlap; });
  return table;
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = build_fields();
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

  for (const Field& field : fields()) {
    const double value = field.value(m);
    if (!std::isfinite(value))
      throw Error("measure: " + std::string(field.column.name) + " = " + std::to_string(value) +
                  " at step " + std::to_string(state.step) +
                  "; expected a finite value (check radii, masses " +
                  "and velocities of the state)");
  }
  return m;
}

std::vector<Column> measurement_columns() {
  std::vector<Column> result;
  result.reserve(fields().size());
  for (const Field& field : fields()) result.push_back(field.column);
  return result;
}

std::vector<double> measurement_row(const Measurement& measurement) {
  std::vector<double> row;
  row.reserve(fields().size());
  for (const Field& field : fields()) row.push_back(field.value(measurement));
  return row;
}

std::string format_measurement(const Measurement& measurement) {
  std::size_t width = 0;
  for (const Field& field : fields())
    width = std::max(width, std::string_view(field.column.name).size());
  std::ostringstream text;
  for (const Field& field : fields()) {
    char value[32];
    std::snprintf(value, sizeof value, "%.10g", field.value(measurement));
    const std::string_view name = field.column.name;
    text << name << std::string(width - name.size(), ' ') << " = " << value << " ["
         << field.column.unit << "]\n";
  }
  return text.str();
}

}  // namespace anisogran
