#include "model/moduli_at_states.hpp"

#include <functional>
#include <map>

#include "core/types.hpp"
#include "model/paper_values.hpp"

namespace anisogran::model {

ModelParameters paper_table_parameters() {
  const auto paper = [](const char* name) { return paper_value(name).value; };
  ModelParameters p;
  // Table moduli_param; g3 of section 4.3 ("g3 ~ 1.22")
  p.bulk = BulkParameters{paper("p0"), paper("gamma_p"), paper("nu_c"), paper("g3")};
  p.a_I = paper("a_I");
  p.a_II = paper("a_II");
  // Eq. (iso_GB) values of the text, g_I of Table moduli_param (the text says ~86)
  p.shear_modulus =
      ShearModulusParameters{paper("shear_to_bulk_ratio_max"), paper("isotropic_fabric_min"),
                             paper("isotropic_fabric_scale"), paper("g_I")};
  return p;
}

namespace {

// One output column: its name, the input columns it needs, the parameters it needs and whether
// they are there, and its value at a row of those inputs.
struct Relation {
  Column name;
  std::vector<Column> needs;
  const char* parameters;
  bool available;
  std::function<double(const std::vector<double>&)> value;
};

}  // namespace

Series moduli_at_states(const ModelParameters& p, const SourcedSeries& states) {
  const ShearModulusParameters g = p.shear_modulus.value_or(ShearModulusParameters{});
  const BulkParameters b = p.bulk.value_or(BulkParameters{});
  const double a_I = p.a_I.value_or(0.0), a_II = p.a_II.value_or(0.0);
  const std::vector<Relation> relations{
      {column::model_bulk_modulus,
       {column::volume_fraction, column::isotropic_fabric, column::isotropic_fabric_log_slope},
       "Eq. (B) fitted",
       p.bulk.has_value(),
       [b](const std::vector<double>& in) { return bulk_modulus(b, in[1], in[0], in[2]); }},
      {column::model_first_anisotropy_ratio,
       {column::deviatoric_fabric},
       "a_I",
       p.a_I.has_value(),
       [a_I](const std::vector<double>& in) { return anisotropy_modulus(a_I, 1.0, in[0]); }},
      {column::model_second_anisotropy_ratio,
       {column::deviatoric_fabric},
       "a_II",
       p.a_II.has_value(),
       [a_II](const std::vector<double>& in) { return anisotropy_modulus(a_II, 1.0, in[0]); }},
      {column::model_initial_shear_to_bulk_ratio,
       {column::isotropic_fabric},
       "Eq. (iso_GB)",
       p.shear_modulus.has_value(),
       [g](const std::vector<double>& in) { return initial_shear_to_bulk_ratio(g, in[0]); }},
      {column::model_shear_to_bulk_ratio,
       {column::isotropic_fabric, column::scaled_deviatoric_stress, column::deviatoric_fabric},
       "Eq. (iso_GB), Eq. (G)",
       p.shear_modulus.has_value(),
       [g](const std::vector<double>& in) {
         return octahedral_shear_modulus(g, 1.0, in[0], in[1], in[2]);
       }},
  };

  std::vector<const Relation*> chosen;
  for (const Relation& r : relations) {
    bool present = r.available;
    for (const Column& need : r.needs) present = present && states.series.has_column(need);
    if (present) chosen.push_back(&r);
  }
  // Each input column checked once (present, unit "1", finite; nu and F_v positive), whichever
  // relations share it.
  std::map<std::string, std::vector<double>> columns;
  for (const Relation* r : chosen)
    for (const Column& need : r->needs) {
      const std::string name = need;
      if (columns.count(name)) continue;
      const std::vector<double>& values = columns[name] = checked_column(states, name);
      if (name == column::volume_fraction || name == column::isotropic_fabric)
        for (std::size_t row = 0; row < values.size(); ++row)
          if (!(values[row] > 0))
            throw Error(states.source + ": column '" + name + "' row " + std::to_string(row) +
                        " is " + format_number(values[row]) + " (expected > 0)");
    }
  if (chosen.empty()) {
    std::string needs;
    for (const Relation& r : relations) {
      needs += std::string(needs.empty() ? "" : ", ") + r.name.name + " (";
      for (const Column& need : r.needs) needs += std::string(need.name) + ", ";
      needs += std::string(r.parameters) + ")";
    }
    throw Error(states.source +
                ": no relation can be evaluated: the columns and the parameters together must "
                "give one of " +
                needs);
  }
  Series out;
  for (std::size_t c = 0; c < states.series.names.size(); ++c)
    out.add_column(states.series.names[c], states.series.units[c]);
  for (const Relation* r : chosen) out.add_column(r->name);
  for (std::size_t row = 0; row < states.series.rows(); ++row) {
    std::vector<double> values;
    for (const auto& column : states.series.columns) values.push_back(column[row]);
    for (const Relation* r : chosen) {
      std::vector<double> in;
      for (const Column& need : r->needs) in.push_back(columns.at(need)[row]);
      values.push_back(r->value(in));
    }
    out.append_row(values);  // throws on a non-finite value
  }
  out.attributes = states.series.attributes;
  return out;
}

}  // namespace anisogran::model
