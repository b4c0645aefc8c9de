#include "model/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/types.hpp"
#include "model/paper_values.hpp"

namespace anisogran::model {

namespace {

constexpr const char* kFormat = "anisogran-model-parameters";

void emit_map(YAML::Emitter& out, std::initializer_list<std::pair<const char*, double>> entries) {
  out << YAML::BeginMap;
  for (const auto& [key, value] : entries) out << YAML::Key << key << YAML::Value << value;
  out << YAML::EndMap;
}

void emit_decay(YAML::Emitter& out, const char* key, const std::optional<VolumeFractionDecay>& d) {
  if (!d) return;
  out << YAML::Key << key << YAML::Value;
  emit_map(
      out,
      {{"at_jamming", d->at_jamming}, {"decay", d->decay}, {"nu_c", d->jamming_volume_fraction}});
}

void emit_model(YAML::Emitter& out, const ModelParameters& m) {
  out << YAML::BeginMap;
  if (m.compression) {
    const auto& c = *m.compression;
    out << YAML::Key << "compression" << YAML::Value;
    emit_map(out, {{"nu_c", c.jamming_volume_fraction},
                   {"C0", c.coordination_at_jamming},
                   {"C1", c.coordination_growth},
                   {"alpha", c.coordination_exponent},
                   {"phi_c", c.rattlers_at_jamming},
                   {"phi_v", c.rattler_decay},
                   {"g3", c.g3}});
  }
  if (m.bulk) {
    out << YAML::Key << "bulk_modulus" << YAML::Value;
    emit_map(out, {{"p0", m.bulk->p0},
                   {"gamma_p", m.bulk->gamma_p},
                   {"nu_c", m.bulk->jamming_volume_fraction},
                   {"g3", m.bulk->g3},
                   {"pressure_exponent", m.bulk->pressure_exponent}});
  }
  if (m.a_I) out << YAML::Key << "a_I" << YAML::Value << *m.a_I;
  if (m.a_II) out << YAML::Key << "a_II" << YAML::Value << *m.a_II;
  if (m.shear_modulus) {
    const auto& g = *m.shear_modulus;
    out << YAML::Key << "shear_modulus" << YAML::Value;
    emit_map(out, {{"ratio_max", g.ratio_max},
                   {"fabric_min", g.fabric_min},
                   {"fabric_scale", g.fabric_scale},
                   {"g_I", g.g_I}});
  }
  if (!m.evolution.empty()) {
    out << YAML::Key << "shear_evolution" << YAML::Value << YAML::BeginSeq;
    for (const auto& e : m.evolution)
      emit_map(out, {{"volume_fraction", e.volume_fraction},
                     {"s_dev_max", e.stress_ratio_max},
                     {"F_dev_max", e.deviatoric_fabric_max},
                     {"beta_F", e.fabric_rate}});
    out << YAML::EndSeq;
  }
  emit_decay(out, "s_dev_max_vs_nu", m.stress_ratio_max_vs_nu);
  emit_decay(out, "F_dev_max_vs_nu", m.fabric_max_vs_nu);
  emit_decay(out, "beta_F_vs_nu", m.fabric_rate_vs_nu);
  out << YAML::EndMap;
}

struct Reader {
  std::string path;
  double number(const YAML::Node& node, const std::string& key, const std::string& where) const {
    const YAML::Node value = node[key];
    if (!value) throw Error(path + ": missing key '" + where + "." + key + "'");
    try {
      const double x = value.as<double>();
      if (!std::isfinite(x)) throw Error("");
      return x;
    } catch (const std::exception&) {
      throw Error(path + ": key '" + where + "." + key + "' is not a finite number");
    }
  }
  std::optional<VolumeFractionDecay> decay(const YAML::Node& model, const std::string& key) const {
    const YAML::Node node = model[key];
    if (!node) return std::nullopt;
    const std::string where = "model." + key;
    return VolumeFractionDecay{number(node, "at_jamming", where), number(node, "decay", where),
                               number(node, "nu_c", where)};
  }
};

}  // namespace

std::string calibration_yaml(const Calibration& calibration, const Provenance& provenance) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "format_version" << YAML::Value << kParametersFormatVersion;
  out << YAML::Key << "tool" << YAML::Value << provenance.tool;
  out << YAML::Key << "tool_version" << YAML::Value << provenance.tool_version;
  out << YAML::Key << "command_line" << YAML::Value << provenance.command_line;
  out << YAML::Key << "created" << YAML::Value << provenance.created;
  out << YAML::Key << "parent_sha256" << YAML::Value << YAML::BeginMap;
  for (const auto& [input, sha] : provenance.parent_sha256)
    out << YAML::Key << input << YAML::Value << sha;
  out << YAML::EndMap;
  out << YAML::Key << "model" << YAML::Value;
  emit_model(out, calibration.model);
  out << YAML::Key << "fits" << YAML::Value << YAML::BeginSeq;
  for (const NamedFit& fit : calibration.fits) {
    const FitResult& r = fit.result;
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << fit.name;
    out << YAML::Key << "equation" << YAML::Value << fit.equation;
    out << YAML::Key << "data" << YAML::Value << fit.data;
    if (fit.volume_fraction)
      out << YAML::Key << "volume_fraction" << YAML::Value << *fit.volume_fraction;
    out << YAML::Key << "condition_number" << YAML::Value << r.condition_number;
    out << YAML::Key << "iterations" << YAML::Value << r.iterations;
    out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < r.names.size(); ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      out << YAML::Key << r.names[i] << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "value" << YAML::Value << r.value[j];
      out << YAML::Key << "standard_error" << YAML::Value << r.standard_error[j];
      out << YAML::Key << "n_points" << YAML::Value << r.n_points;
      out << YAML::Key << "dof" << YAML::Value << r.dof;
      out << YAML::Key << "r_squared" << YAML::Value << r.r_squared;
      out << YAML::Key << "reduced_chi2" << YAML::Value << r.reduced_chi2;
      out << YAML::Key << "flag" << YAML::Value << to_string(r.flag);
      out << YAML::EndMap;
    }
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "notes" << YAML::Value << YAML::BeginSeq;
  for (const auto& note : calibration.notes) out << note;
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

ModelParameters read_parameters_yaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw Error("cannot read parameters '" + path + "': " + e.what());
  }
  if (!root.IsMap() || !root["format"] || root["format"].as<std::string>() != kFormat)
    throw Error(path + ": not a parameters file (expected format: " + std::string(kFormat) +
                ", as written by fit)");
  if (!root["format_version"] || root["format_version"].as<int>() != kParametersFormatVersion)
    throw Error(path + ": format_version is not " + std::to_string(kParametersFormatVersion));
  const YAML::Node model = root["model"];
  if (!model || !model.IsMap()) throw Error(path + ": missing map 'model'");
  const Reader read{path};
  ModelParameters m;
  if (const YAML::Node c = model["compression"]) {
    const std::string w = "model.compression";
    m.compression = CompressionRelations{read.number(c, "nu_c", w),  read.number(c, "C0", w),
                                         read.number(c, "C1", w),    read.number(c, "alpha", w),
                                         read.number(c, "phi_c", w), read.number(c, "phi_v", w),
                                         read.number(c, "g3", w)};
  }
  if (const YAML::Node b = model["bulk_modulus"]) {
    const std::string w = "model.bulk_modulus";
    // pressure_exponent: absent in files of the linear law written before it was recorded
    m.bulk = BulkParameters{read.number(b, "p0", w), read.number(b, "gamma_p", w),
                            read.number(b, "nu_c", w), read.number(b, "g3", w),
                            b["pressure_exponent"] ? read.number(b, "pressure_exponent", w) : 1.0};
  }
  if (model["a_I"]) m.a_I = read.number(model, "a_I", "model");
  if (model["a_II"]) m.a_II = read.number(model, "a_II", "model");
  if (const YAML::Node g = model["shear_modulus"]) {
    const std::string w = "model.shear_modulus";
    m.shear_modulus =
        ShearModulusParameters{read.number(g, "ratio_max", w), read.number(g, "fabric_min", w),
                               read.number(g, "fabric_scale", w), read.number(g, "g_I", w)};
  }
  if (const YAML::Node list = model["shear_evolution"]) {
    if (!list.IsSequence()) throw Error(path + ": 'model.shear_evolution' is not a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string w = "model.shear_evolution[" + std::to_string(i) + "]";
      m.evolution.push_back(
          {read.number(list[i], "volume_fraction", w), read.number(list[i], "s_dev_max", w),
           read.number(list[i], "F_dev_max", w), read.number(list[i], "beta_F", w)});
    }
  }
  m.stress_ratio_max_vs_nu = read.decay(model, "s_dev_max_vs_nu");
  m.fabric_max_vs_nu = read.decay(model, "F_dev_max_vs_nu");
  m.fabric_rate_vs_nu = read.decay(model, "beta_F_vs_nu");
  return m;
}

Series calibration_series(const Calibration& calibration, const std::string& yaml) {
  Series series;
  for (const Column& c :
       {column::value, column::standard_error, column::n_points, column::dof, column::reduced_chi2,
        column::r_squared, column::condition_number, column::flag, column::volume_fraction})
    series.add_column(c);
  std::string rows;
  for (const NamedFit& fit : calibration.fits) {
    const FitResult& r = fit.result;
    for (std::size_t i = 0; i < r.names.size(); ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      // flag: 0 ok, 1 not_converged, 2 ill_conditioned; volume_fraction 0: not a per-series fit.
      series.append_row({r.value[j], r.standard_error[j], double(r.n_points), double(r.dof),
                         r.reduced_chi2, r.r_squared, r.condition_number,
                         double(static_cast<int>(r.flag)), fit.volume_fraction.value_or(0.0)});
      rows += (rows.empty() ? "" : ";") + fit.name + "/" + r.names[i];
    }
  }
  series.attributes["parameters_format"] = kFormat;
  series.attributes["rows"] = rows;
  series.attributes["parameters_yaml"] = yaml;
  return series;
}

std::vector<ComparisonRow> paper_comparison(const Calibration& calibration) {
  const auto value = [&](const std::string& fit_name, const std::string& parameter,
                         std::optional<double> nu = std::nullopt) -> std::string {
    for (const NamedFit& fit : calibration.fits) {
      if (fit.name != fit_name) continue;
      if (nu && (!fit.volume_fraction || std::abs(*fit.volume_fraction - *nu) > 5e-4)) continue;
      const auto& names = fit.result.names;
      if (std::find(names.begin(), names.end(), parameter) == names.end())
        return "held, not fitted (see notes)";  // a reduced fit of degenerate data
      std::ostringstream out;
      out << std::setprecision(4) << fit.result[parameter] << " ± " << std::setprecision(2)
          << fit.result.error(parameter);
      if (fit.result.flag != FitFlag::ok) out << " (" << to_string(fit.result.flag) << ")";
      return out.str();
    }
    return "not fitted";
  };
  // s_dev^max, F_dev^max, beta_F at the paper's volume fractions: the series at nu, else the
  // nu-relations.
  const auto at_nu = [&](double nu, const std::string& fit_name, const std::string& parameter,
                         double ShearEvolution::*member) -> std::string {
    const std::string direct = value(fit_name, parameter, nu);
    if (direct != "not fitted") return direct + " (series at " + format_number(nu) + ")";
    try {
      std::ostringstream out;
      out << std::setprecision(4) << evolution_at(calibration.model, nu).*member
          << " (nu-relation)";
      return out.str();
    } catch (const Error&) {
      return "not fitted";
    }
  };
  std::string jamming_fabric = "not fitted";
  if (const auto& c = calibration.model.compression) {
    std::ostringstream out;
    out << std::setprecision(4)
        << c->g3 * c->jamming_volume_fraction * c->coordination_at_jamming *
               (1 - c->rattlers_at_jamming)
        << " (Eq. (Fveqn) at nu_c)";
    jamming_fabric = out.str();
  }
  std::string minimum_bulk = "not fitted";
  if (const auto& b = calibration.model.bulk; b && calibration.model.compression) {
    const auto& c = *calibration.model.compression;
    std::ostringstream out;
    out << std::setprecision(4)
        << b->p0 * c.coordination_at_jamming * (1 - c.rattlers_at_jamming) *
               c.jamming_volume_fraction / b->jamming_volume_fraction
        << " (Eq. (B) at nu_c)";
    minimum_bulk = out.str();
  }
  const auto paper = [](const char* name) { return shown(paper_value(name)); };
  return {
      {"p0 (Eq. (B))", value(column::bulk_modulus, "p0"), paper("p0"), ""},
      {"gamma_p (Eq. (B))", value(column::bulk_modulus, "gamma_p"), paper("gamma_p"), ""},
      {"nu_c (Eq. (B))", value(column::bulk_modulus, "nu_c"), paper("nu_c"), ""},
      {"nu_c (compression branch)", value("compression_branch", "nu_c"), "",
       paper("jamming_volume_fraction_branch_low") + "-" +
           paper("jamming_volume_fraction_branch_high")},
      {"a_I (Eq. (A_1))", value(column::first_anisotropy_modulus, "a_I"), paper("a_I"),
       paper("a_I_text")},
      {"a_II (Eq. (A_2))", value(column::second_anisotropy_modulus, "a_II"), paper("a_II"), ""},
      {"g_I (Eq. (G))", value(column::octahedral_shear_modulus, "g_I"), paper("g_I"),
       paper("g_I_text")},
      {"(G/B)_max (Eq. (iso_GB))", value(column::octahedral_shear_modulus, "ratio_max"), "",
       paper("shear_to_bulk_ratio_max")},
      {"F_v^min (Eq. (iso_GB))", value(column::octahedral_shear_modulus, "fabric_min"), "",
       paper("isotropic_fabric_min")},
      {"F_v^alpha (Eq. (iso_GB))", value(column::octahedral_shear_modulus, "fabric_scale"), "",
       paper("isotropic_fabric_scale")},
      {"F_v at jamming", jamming_fabric, "",
       paper("isotropic_fabric_at_jamming") + " (C* = " + paper("coordination_at_jamming") +
           ", phi_c = " + paper("rattlers_at_jamming") + ")"},
      {"B^min (at jamming)", minimum_bulk, "", paper("bulk_modulus_min")},
      {"g3 (Eq. (Fveqn))", value("isotropic_fabric_scale", "g3"), "", paper("g3")},
      {"C0 = C* at jamming", value("compression_branch", "C0"), "",
       paper("coordination_at_jamming")},
      {"phi_c (rattlers at jamming)", value("compression_branch", "phi_c"), "",
       paper("rattlers_at_jamming")},
      {"s_dev^max at nu = 0.711",
       at_nu(0.711, "stress_ratio_evolution", "s_dev_max", &ShearEvolution::stress_ratio_max), "",
       paper("stress_ratio_max_0711")},
      {"F_dev^max at nu = 0.711",
       at_nu(0.711, "deviatoric_fabric_evolution", "F_dev_max",
             &ShearEvolution::deviatoric_fabric_max),
       "", paper("deviatoric_fabric_max_0711")},
      // The paper's beta_F come from its Refs' relations, not from a fit it shows; ours is one
      // exponential over a whole series. docs/paper_notes.md (beta_F) explains why the two differ.
      {"beta_F at nu = 0.711 (exponential over the whole series)",
       at_nu(0.711, "deviatoric_fabric_evolution", "beta_F", &ShearEvolution::fabric_rate), "",
       paper("fabric_rate_0711") + " (Refs.' relations)"},
      {"F_dev^max at nu = 0.706",
       at_nu(0.706, "deviatoric_fabric_evolution", "F_dev_max",
             &ShearEvolution::deviatoric_fabric_max),
       "", paper("deviatoric_fabric_max_0706") + " (Fig. LONG)"},
      {"beta_F at nu = 0.706 (exponential over the whole series)",
       at_nu(0.706, "deviatoric_fabric_evolution", "beta_F", &ShearEvolution::fabric_rate), "",
       paper("fabric_rate_0706") + " (Fig. LONG, Refs.' relations)"},
  };
}

std::string comparison_markdown(const std::vector<ComparisonRow>& rows) {
  std::ostringstream out;
  out << "| quantity | fitted (± standard error) | paper, Table moduli_param | paper, text |\n"
      << "|---|---|---|---|\n";
  for (const auto& r : rows)
    out << "| " << r.quantity << " | " << r.fitted << " | " << r.paper_table << " | "
        << r.paper_text << " |\n";
  return out.str();
}

std::string comparison_csv(const std::vector<ComparisonRow>& rows) {
  const auto quote = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::ostringstream out;
  out << "quantity,fitted,paper_table,paper_text\n";
  for (const auto& r : rows)
    out << quote(r.quantity) << "," << quote(r.fitted) << "," << quote(r.paper_table) << ","
        << quote(r.paper_text) << "\n";
  return out.str();
}

}  // namespace anisogran::model
