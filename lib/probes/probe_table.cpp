#include "probes/probe_table.hpp"

#include <string>
#include <utility>

namespace anisogran {

namespace {

// A row built column by column: the first row of a table names its columns.
class Row {
 public:
  void add(std::string name, double value, std::string unit = "1") {
    columns_.emplace_back(std::move(name), std::move(unit));
    values_.push_back(value);
  }
  void add_count(std::string name, std::int64_t value) {
    add(std::move(name), static_cast<double>(value));
  }
  void append_to(Series& series) const {
    if (series.names.empty())
      for (const auto& [name, unit] : columns_) series.add_column(name, unit);
    series.append_row(values_);
  }

 private:
  std::vector<std::pair<std::string, std::string>> columns_;
  std::vector<double> values_;
};

void add_reference(Row& row, const Measurement& m) {
  row.add("deviatoric_strain", m.deviatoric_strain);
  row.add("volume_fraction", m.volume_fraction);
  row.add("isotropic_fabric", m.isotropic_fabric);
  row.add("deviatoric_fabric", m.deviatoric_fabric);
  row.add("scaled_pressure", m.scaled_pressure);
  row.add("scaled_deviatoric_stress", m.scaled_deviatoric_stress);
  row.add("corrected_coordination_number", m.coordination.corrected_coordination_number);
  row.add("reduced_coordination_number", m.coordination.reduced_coordination_number);
}

void add_response(Row& row, const std::string& prefix, const ProbeResponse& r) {
  row.add(prefix + "scaled_pressure", r.scaled_pressure);
  row.add(prefix + "scaled_deviatoric_stress", r.scaled_deviatoric_stress);
  row.add(prefix + "scaled_path_deviatoric_stress", r.scaled_path_deviatoric_stress);
  row.add(prefix + "isotropic_fabric", r.isotropic_fabric);
  row.add(prefix + "deviatoric_fabric", r.deviatoric_fabric);
  row.add(prefix + "corrected_coordination_number", r.corrected_coordination_number);
  row.add(prefix + "reduced_coordination_number", r.reduced_coordination_number);
  row.add_count(prefix + "contact_pairs", r.contact_pairs);
}

void add_moduli(Row& row, const std::string& prefix, const ElasticModuli& m,
                const std::string& suffix) {
  row.add(prefix + "bulk_modulus" + suffix, m.bulk_modulus);
  row.add(prefix + "first_anisotropy_modulus" + suffix, m.first_anisotropy_modulus);
  row.add(prefix + "second_anisotropy_modulus" + suffix, m.second_anisotropy_modulus);
  row.add(prefix + "octahedral_shear_modulus" + suffix, m.octahedral_shear_modulus);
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
    row.add("amplitude", std::abs(p.applied_strain));
    row.add("sign", p.applied_strain < 0 ? -1.0 : 1.0);
    row.add("applied_strain", p.applied_strain);
    row.add("strain_rate", p.strain_rate, "1/s");
    row.add_count("strain_steps", p.loading.strain_steps);
    row.add_count("relax_steps", p.loading.relaxation.steps);
    row.add("relaxed", p.loading.relaxation.stopped_by == RelaxStop::equilibrium ? 1.0 : 0.0);
    add_response(row, "delta_", p.loading.response);
    row.add_count("contacts_opened", p.loading.response.contacts_opened);
    row.add_count("contacts_closed", p.loading.response.contacts_closed);
    row.add("contacts_changed", p.loading.response.contacts_changed() ? 1.0 : 0.0);
    if (unloading) {
      add_response(row, "residual_", p.unloading->response);
      row.add_count("residual_contacts_opened", p.unloading->response.contacts_opened);
      row.add_count("residual_contacts_closed", p.unloading->response.contacts_closed);
      row.add_count("unloading_relax_steps", p.unloading->relaxation.steps);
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
  row.add("amplitude", moduli.amplitude);
  add_moduli(row, "", moduli.central, "");
  add_moduli(row, "", moduli.plus, "_plus");
  add_moduli(row, "", moduli.minus, "_minus");
  add_moduli(row, "magnitude_", moduli.magnitude_central, "");
  row.add("contacts_changed", moduli.contacts_changed() ? 1.0 : 0.0);
  row.add_count("probe_steps", steps);
  if (linear) {
    const ElasticModuli magnitude{linear->bulk_modulus, linear->first_anisotropy_modulus,
                                  linear->second_anisotropy_modulus,
                                  linear->octahedral_shear_modulus};
    add_moduli(row, "linear_response_", linear->path_projected, "");
    add_moduli(row, "linear_response_magnitude_", magnitude, "");
  }
  row.append_to(series);
  return series;
}

}  // namespace anisogran
