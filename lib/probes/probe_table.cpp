#include "probes/probe_table.hpp"

#include <array>
#include <string>
#include <string_view>
#include <utility>

namespace anisogran {

namespace {

// A row built column by column: the first row of a table names its columns (registry columns,
// lib/core/columns.yaml, in their units).
class Row {
 public:
  void add(const Column& column, double value) {
    columns_.push_back(column);
    values_.push_back(value);
  }
  void add_count(const Column& column, std::int64_t value) {
    add(column, static_cast<double>(value));
  }
  void append_to(Series& series) const {
    if (series.names.empty())
      for (const Column& column : columns_) series.add_column(column);
    series.append_row(values_);
  }

 private:
  std::vector<Column> columns_;
  std::vector<double> values_;
};

void add_reference(Row& row, const Measurement& m) {
  row.add(column::deviatoric_strain, m.deviatoric_strain);
  row.add(column::volume_fraction, m.volume_fraction);
  row.add(column::isotropic_fabric, m.isotropic_fabric);
  row.add(column::deviatoric_fabric, m.deviatoric_fabric);
  row.add(column::scaled_pressure, m.scaled_pressure);
  row.add(column::scaled_deviatoric_stress, m.scaled_deviatoric_stress);
  row.add(column::corrected_coordination_number, m.coordination.corrected_coordination_number);
  row.add(column::reduced_coordination_number, m.coordination.reduced_coordination_number);
}

// A response's columns: a family of the registry's set <response> (delta_<response>,
// residual_<response>), whose order add_response follows.
using ResponseColumns = std::array<Column, 8>;
constexpr bool same(const Column& a, const Column& b) { return std::string_view(a.name) == b.name; }
static_assert(same(column::set::response[0], column::scaled_pressure) &&
                  same(column::set::response[1], column::scaled_deviatoric_stress) &&
                  same(column::set::response[2], column::scaled_path_deviatoric_stress) &&
                  same(column::set::response[3], column::isotropic_fabric) &&
                  same(column::set::response[4], column::deviatoric_fabric) &&
                  same(column::set::response[5], column::corrected_coordination_number) &&
                  same(column::set::response[6], column::reduced_coordination_number) &&
                  same(column::set::response[7], column::contact_pairs),
              "lib/core/columns.yaml's set <response> is not in add_response's order");

void add_response(Row& row, const ResponseColumns& c, const ProbeResponse& r) {
  row.add(c[0], r.scaled_pressure);
  row.add(c[1], r.scaled_deviatoric_stress);
  row.add(c[2], r.scaled_path_deviatoric_stress);
  row.add(c[3], r.isotropic_fabric);
  row.add(c[4], r.deviatoric_fabric);
  row.add(c[5], r.corrected_coordination_number);
  row.add(c[6], r.reduced_coordination_number);
  row.add_count(c[7], r.contact_pairs);
}

// The four moduli's columns: the registry's set <modulus> or a family of it, whose order
// add_moduli follows.
using ModuliColumns = std::array<Column, 4>;
static_assert(same(column::set::modulus[0], column::bulk_modulus) &&
                  same(column::set::modulus[1], column::first_anisotropy_modulus) &&
                  same(column::set::modulus[2], column::second_anisotropy_modulus) &&
                  same(column::set::modulus[3], column::octahedral_shear_modulus),
              "lib/core/columns.yaml's set <modulus> is not in add_moduli's order");

void add_moduli(Row& row, const ModuliColumns& c, const ElasticModuli& m) {
  row.add(c[0], m.bulk_modulus);
  row.add(c[1], m.first_anisotropy_modulus);
  row.add(c[2], m.second_anisotropy_modulus);
  row.add(c[3], m.octahedral_shear_modulus);
}

void add_settings(Series& series, const StrainProbe& probe) {
  const ProbeOptions& o = probe.options();
  series.attributes["relax_method"] = to_string(o.relax_method);
  series.attributes["kinetic_tolerance"] = exact_number(o.relax_criteria.kinetic_ratio);
  series.attributes["force_tolerance"] = exact_number(o.relax_criteria.force_ratio);
  series.attributes["strain_rate"] =
      o.strain_rate ? exact_number(*o.strain_rate) + " 1/s"
                    : "amplitude / (" + std::to_string(o.probe_steps) + " time steps)";
  series.attributes["reference_relax_steps"] = std::to_string(probe.reference_relaxation().steps);
}

}  // namespace

Series probe_table(const StrainProbe& probe, const std::vector<ProbeResult>& results) {
  Series series;
  add_settings(series, probe);
  if (results.empty()) return series;
  const bool unloading = results.front().unloading.has_value();
  const ProbeMode mode = results.front().mode;
  series.attributes["mode"] = to_string(mode);
  for (const ProbeResult& p : results) {
    if (p.unloading.has_value() != unloading || p.mode != mode)
      throw Error(
          "probe table: every probe must have the same mode and the same kind (all "
          "load-unload or none)");
    Row row;
    add_reference(row, probe.reference_measurement());
    row.add(column::amplitude, std::abs(p.applied_strain));
    row.add(column::sign, p.applied_strain < 0 ? -1.0 : 1.0);
    row.add(column::applied_strain, p.applied_strain);
    row.add(column::strain_rate, p.strain_rate);
    row.add_count(column::strain_steps, p.loading.strain_steps);
    row.add_count(column::relax_steps, p.loading.relaxation.steps);
    row.add(column::relaxed, p.loading.relaxation.stopped_by == RelaxStop::equilibrium ? 1.0 : 0.0);
    add_response(row, column::family::delta_response, p.loading.response);
    row.add_count(column::contacts_opened, p.loading.response.contacts_opened);
    row.add_count(column::contacts_closed, p.loading.response.contacts_closed);
    row.add(column::contacts_changed, p.loading.response.contacts_changed() ? 1.0 : 0.0);
    if (unloading) {
      add_response(row, column::family::residual_response, p.unloading->response);
      row.add_count(column::residual_contacts_opened, p.unloading->response.contacts_opened);
      row.add_count(column::residual_contacts_closed, p.unloading->response.contacts_closed);
      row.add_count(column::unloading_relax_steps, p.unloading->relaxation.steps);
    }
    row.append_to(series);
  }
  return series;
}

Series moduli_table(const StrainProbe& probe, const ProbeModuli& moduli,
                    const LinearResponse* linear) {
  Series series;
  add_settings(series, probe);
  std::int64_t steps = 0;
  for (const ProbeResult& p : moduli.probes)
    steps += p.loading.strain_steps + p.loading.relaxation.steps;
  Row row;
  add_reference(row, probe.reference_measurement());
  row.add(column::amplitude, moduli.amplitude);
  add_moduli(row, column::set::modulus, moduli.central);
  add_moduli(row, column::family::modulus_plus, moduli.plus);
  add_moduli(row, column::family::modulus_minus, moduli.minus);
  add_moduli(row, column::family::magnitude_modulus, moduli.magnitude_central);
  row.add(column::contacts_changed, moduli.contacts_changed() ? 1.0 : 0.0);
  row.add_count(column::probe_steps, steps);
  if (linear) {
    const ElasticModuli magnitude{linear->bulk_modulus, linear->first_anisotropy_modulus,
                                  linear->second_anisotropy_modulus,
                                  linear->octahedral_shear_modulus};
    add_moduli(row, column::family::linear_response_modulus, linear->path_projected);
    add_moduli(row, column::family::linear_response_magnitude_modulus, magnitude);
  }
  row.append_to(series);
  return series;
}

}  // namespace anisogran
