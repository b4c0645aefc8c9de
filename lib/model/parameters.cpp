#include "model/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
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

std::string calibration_yaml(const std::vector<Calibration>& calibrations,
                             const Provenance& provenance) {
  if (calibrations.empty()) throw Error("calibration_yaml: no calibration");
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
  // `model` is the first calibration's: the one predict reads.
  out << YAML::Key << "calibration" << YAML::Value << to_string(calibrations.front().mode);
  out << YAML::Key << "model" << YAML::Value;
  emit_model(out, calibrations.front().model);
  out << YAML::Key << "calibrations" << YAML::Value << YAML::BeginMap;
  for (const Calibration& calibration : calibrations) {
    out << YAML::Key << to_string(calibration.mode) << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "model" << YAML::Value;
    emit_model(out, calibration.model);
    out << YAML::Key << "row_selections" << YAML::Value << YAML::BeginSeq;
    for (const RowSelection& selection : calibration.selections) {
      out << YAML::BeginMap << YAML::Key << "relation" << YAML::Value << selection.relation
          << YAML::Key << "source" << YAML::Value << selection.source << YAML::Key << "used"
          << YAML::Value << selection.used << YAML::Key << "dropped" << YAML::Value
          << YAML::BeginMap;
      for (const auto& [reason, rows] : selection.dropped)
        out << YAML::Key << reason << YAML::Value << rows;
      out << YAML::EndMap << YAML::EndMap;
    }
    out << YAML::EndSeq;
    if (!calibration.curves.empty()) {
      out << YAML::Key << "shear_curves" << YAML::Value << YAML::BeginSeq;
      for (const ShearCurveReport& c : calibration.curves) {
        out << YAML::BeginMap << YAML::Key << "volume_fraction" << YAML::Value << c.volume_fraction
            << YAML::Key << "series" << YAML::Value << c.series;
        for (const auto& [key, shape] :
             {std::pair{"s_dev", &c.stress_ratio}, std::pair{"F_dev", &c.fabric}}) {
          out << YAML::Key << key << YAML::Value;
          emit_map(out, {{"peak", shape->peak},
                         {"peak_strain", shape->peak_strain},
                         {"plateau", shape->plateau},
                         {"plateau_standard_error", shape->plateau_standard_error}});
        }
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "fits" << YAML::Value << YAML::BeginSeq;
  for (const Calibration& calibration : calibrations)
    for (const NamedFit& fit : calibration.fits) {
      const FitResult& r = fit.result;
      out << YAML::BeginMap;
      out << YAML::Key << "calibration" << YAML::Value << to_string(calibration.mode);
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
  for (const Calibration& calibration : calibrations)
    for (const auto& note : calibration.notes) out << to_string(calibration.mode) + ": " + note;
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

Series calibration_series(const std::vector<Calibration>& calibrations, const std::string& yaml) {
  Series series;
  for (const Column& c :
       {column::value, column::standard_error, column::n_points, column::dof, column::reduced_chi2,
        column::r_squared, column::condition_number, column::flag, column::volume_fraction})
    series.add_column(c);
  std::string rows;
  for (const Calibration& calibration : calibrations)
    for (const NamedFit& fit : calibration.fits) {
      const FitResult& r = fit.result;
      for (std::size_t i = 0; i < r.names.size(); ++i) {
        const auto j = static_cast<Eigen::Index>(i);
        // flag: 0 ok, 1 not_converged, 2 ill_conditioned; volume_fraction 0: not a per-series fit.
        series.append_row({r.value[j], r.standard_error[j], double(r.n_points), double(r.dof),
                           r.reduced_chi2, r.r_squared, r.condition_number,
                           double(static_cast<int>(r.flag)), fit.volume_fraction.value_or(0.0)});
        if (!rows.empty()) rows += ';';
        rows += to_string(calibration.mode);
        rows += ':';
        rows += fit.name + "/" + r.names[i];
      }
    }
  series.attributes["parameters_format"] = kFormat;
  series.attributes["rows"] = rows;
  series.attributes["parameters_yaml"] = yaml;
  return series;
}

std::string paper_verdict(double value, double standard_error, const PaperReference& reference) {
  const double low = reference.value, high = reference.high.value_or(reference.value);
  const double combined = std::hypot(standard_error, reference.error.value_or(0.0));
  const double below = low - value, above = value - high;  // > 0: outside on that side
  const double distance = std::max({below, above, 0.0});
  const bool agrees = distance <= 2 * combined ||
                      (reference.approximate && distance <= 0.1 * std::abs(reference.value));
  if (agrees) return "yes";
  const double nearest = above > 0 ? high : low;
  std::ostringstream out;
  out << "no (" << std::showpos << std::setprecision(2) << 100 * (value - nearest) / nearest
      << " %)";
  return out.str();
}

namespace {

// One calibration's value of a Table-1 quantity.
struct Cell {
  std::optional<double> value, error;
  std::string text;   // as shown
  bool held = false;  // an input of the calibration, not a result
};

Cell shown_cell(double value, double error, const std::string& remark = "") {
  std::ostringstream out;
  out << std::setprecision(4) << value << " ± " << std::setprecision(2) << error << remark;
  return {value, error, out.str(), false};
}

Cell held_cell(double value, const std::string& why) {
  std::ostringstream out;
  out << std::setprecision(4) << value << " (held: " << why << ")";
  return {value, std::nullopt, out.str(), true};
}

const NamedFit* fit_of(const Calibration& c, const std::string& name,
                       std::optional<double> nu = std::nullopt) {
  for (const NamedFit& fit : c.fits) {
    if (fit.name != name) continue;
    if (nu && (!fit.volume_fraction || std::abs(*fit.volume_fraction - *nu) > 5e-4)) continue;
    return &fit;
  }
  return nullptr;
}

bool has_parameter(const NamedFit* fit, const std::string& parameter) {
  if (!fit) return false;
  const auto& names = fit->result.names;
  return std::find(names.begin(), names.end(), parameter) != names.end();
}

Cell fitted_cell(const Calibration& c, const std::string& name, const std::string& parameter,
                 std::optional<double> nu = std::nullopt) {
  const NamedFit* fit = fit_of(c, name, nu);
  if (!fit) return {std::nullopt, std::nullopt, "not fitted", false};
  if (!has_parameter(fit, parameter))
    return {std::nullopt, std::nullopt, "held, not fitted (see notes)", true};
  const FitResult& r = fit->result;
  return shown_cell(r[parameter], r.error(parameter),
                    r.flag != FitFlag::ok ? " (" + to_string(r.flag) + ")" : "");
}

// The relative standard error of a product of fitted factors (first order, uncorrelated); a
// factor held by the calibration has no error of its own.
struct ErrorFactor {
  std::string fit, parameter;
  bool complement;  // the factor is 1 - the parameter
};
double relative_error(const Calibration& c, const std::vector<ErrorFactor>& factors) {
  double sum = 0;
  for (const auto& [name, parameter, complement] : factors) {
    const NamedFit* fit = fit_of(c, name);
    if (!has_parameter(fit, parameter)) continue;  // held: no error of its own
    const double value = fit->result[parameter], error = fit->result.error(parameter);
    sum += std::pow(error / (complement ? 1 - value : value), 2);
  }
  return std::sqrt(sum);
}

std::string held_reason(CalibrationMode mode) {
  return mode == CalibrationMode::paper ? "the paper's" : "the compression branch's";
}

}  // namespace

std::vector<ComparisonRow> paper_comparison(const std::vector<Calibration>& calibrations) {
  const auto paper = [](const char* name) { return shown(paper_value(name)); };
  const auto reference = [](const char* name) {
    const PaperValue& v = paper_value(name);
    return PaperReference{v.value, v.error, v.approximate, std::nullopt};
  };
  struct Quantity {
    std::string name, paper_table, paper_text;
    std::optional<PaperReference> reference;
    bool counted;
    std::function<Cell(const Calibration&)> cell;
  };
  // s_dev^max, F_dev^max, beta_F at the paper's volume fractions: the series at nu, else the
  // nu-relations.
  const auto at_nu = [](double nu, const std::string& fit_name, const std::string& parameter,
                        double ShearEvolution::*member) {
    return [=](const Calibration& c) -> Cell {
      Cell direct = fitted_cell(c, fit_name, parameter, nu);
      if (direct.value) {
        direct.text += " (series at " + format_number(nu) + ")";
        return direct;
      }
      try {
        const double value = evolution_at(c.model, nu).*member;
        std::ostringstream out;
        out << std::setprecision(4) << value << " (nu-relation)";
        return {value, std::nullopt, out.str(), false};
      } catch (const Error&) {
        return {std::nullopt, std::nullopt, "not fitted", false};
      }
    };
  };
  const auto shape_at = [](double nu, bool fabric, bool peak) {
    return [=](const Calibration& c) -> Cell {
      for (const ShearCurveReport& r : c.curves) {
        if (std::abs(r.volume_fraction - nu) > 5e-4) continue;
        const CurveShape& s = fabric ? r.fabric : r.stress_ratio;
        std::ostringstream out;
        out << std::setprecision(4);
        if (peak) {
          out << s.peak << " at eps_dev = " << std::setprecision(3) << s.peak_strain;
          return {s.peak, std::nullopt, out.str(), false};
        }
        out << s.plateau << " ± " << std::setprecision(2) << s.plateau_standard_error;
        return {s.plateau, s.plateau_standard_error, out.str(), false};
      }
      return {std::nullopt, std::nullopt, "", false};
    };
  };
  const auto bulk_jamming = [](const Calibration& c) -> Cell {
    if (!c.model.bulk) return {std::nullopt, std::nullopt, "not fitted", false};
    if (c.mode == CalibrationMode::free) return fitted_cell(c, column::bulk_modulus, "nu_c");
    return held_cell(c.model.bulk->jamming_volume_fraction, held_reason(c.mode));
  };
  const auto fabric_min = [](const Calibration& c) -> Cell {
    const Cell fitted = fitted_cell(c, column::octahedral_shear_modulus, "fabric_min");
    if (fitted.value || !c.model.shear_modulus || c.mode == CalibrationMode::free) return fitted;
    return held_cell(c.model.shear_modulus->fabric_min, "the jamming fabric");
  };
  const auto jamming_fabric_cell = [](const Calibration& c) -> Cell {
    if (!c.model.compression) return {std::nullopt, std::nullopt, "not fitted", false};
    const CompressionRelations& r = *c.model.compression;
    const double nu_c = c.model.bulk && c.mode == CalibrationMode::paper
                            ? c.model.bulk->jamming_volume_fraction
                            : r.jamming_volume_fraction;
    const double value = jamming_fabric(r, nu_c);
    std::vector<ErrorFactor> factors{{"isotropic_fabric_scale", "g3", false},
                                     {"compression_branch", "C0", false},
                                     {"compression_branch", "phi_c", true}};
    if (c.mode != CalibrationMode::paper) factors.push_back({"compression_branch", "nu_c", false});
    const double error = value * relative_error(c, factors);
    return shown_cell(value, error, " (Eq. (Fveqn) at nu_c)");
  };
  const auto minimum_bulk = [](const Calibration& c) -> Cell {
    if (!c.model.bulk || !c.model.compression)
      return {std::nullopt, std::nullopt, "not fitted", false};
    const auto& b = *c.model.bulk;
    const auto& r = *c.model.compression;
    // Eq. (B) at x -> 0, p0 F_v / (g3 nu_c), with the calibration's jamming fabric (taken at its
    // own nu_c of Eq. (B) in the paper's way, as F_v^min: then B^min = p0 C0 (1 - phi_c)).
    const double fabric_nu_c =
        c.mode == CalibrationMode::paper ? b.jamming_volume_fraction : r.jamming_volume_fraction;
    const double value = b.p0 * jamming_fabric(r, fabric_nu_c) / (b.g3 * b.jamming_volume_fraction);
    const double error = value * relative_error(c, {{column::bulk_modulus.name, "p0", false},
                                                    {"compression_branch", "C0", false},
                                                    {"compression_branch", "phi_c", true}});
    return shown_cell(value, error, " (Eq. (B) at nu_c)");
  };
  const auto g3 = [](const Calibration& c) -> Cell {
    const Cell fitted = fitted_cell(c, "isotropic_fabric_scale", "g3");
    if (fitted.value || !c.model.compression) return fitted;
    return held_cell(c.model.compression->g3, c.mode == CalibrationMode::paper
                                                  ? "the paper's"
                                                  : "given on the command line");
  };
  const auto fitted = [](const std::string& name, const std::string& parameter) {
    return [=](const Calibration& c) { return fitted_cell(c, name, parameter); };
  };
  const std::string bulk = column::bulk_modulus.name;
  const std::string first = column::first_anisotropy_modulus.name;
  const std::string second = column::second_anisotropy_modulus.name;
  const std::string shear = column::octahedral_shear_modulus.name;
  const PaperReference branch{paper_value("jamming_volume_fraction_branch_low").value, std::nullopt,
                              false, paper_value("jamming_volume_fraction_branch_high").value};
  const std::vector<Quantity> quantities{
      {"p0 (Eq. (B))", paper("p0"), "", reference("p0"), true, fitted(bulk, "p0")},
      {"gamma_p (Eq. (B))", paper("gamma_p"), "", reference("gamma_p"), true,
       fitted(bulk, "gamma_p")},
      {"nu_c (Eq. (B))", paper("nu_c"), "", reference("nu_c"), true, bulk_jamming},
      {"nu_c (compression branch)", "",
       paper("jamming_volume_fraction_branch_low") + "-" +
           paper("jamming_volume_fraction_branch_high"),
       branch, true, fitted("compression_branch", "nu_c")},
      {"a_I (Eq. (A_1))", paper("a_I"), paper("a_I_text"), reference("a_I"), true,
       fitted(first, "a_I")},
      {"a_I against the magnitude F_dev", paper("a_I"), paper("a_I_text"), reference("a_I"), false,
       fitted(first + kMagnitudeSuffix, "a_I")},
      {"a_II (Eq. (A_2))", paper("a_II"), "", reference("a_II"), true, fitted(second, "a_II")},
      {"a_II against the magnitude F_dev", paper("a_II"), "", reference("a_II"), false,
       fitted(second + kMagnitudeSuffix, "a_II")},
      {"g_I (Eq. (G))", paper("g_I"), paper("g_I_text"), reference("g_I"), true,
       fitted(shear, "g_I")},
      {"(G/B)_max (Eq. (iso_GB))", "", paper("shear_to_bulk_ratio_max"),
       reference("shear_to_bulk_ratio_max"), true, fitted(shear, "ratio_max")},
      {"F_v^min (Eq. (iso_GB))", "", paper("isotropic_fabric_min"),
       reference("isotropic_fabric_min"), true, fabric_min},
      {"F_v^alpha (Eq. (iso_GB))", "", paper("isotropic_fabric_scale"),
       reference("isotropic_fabric_scale"), true, fitted(shear, "fabric_scale")},
      {"F_v at jamming", "",
       paper("isotropic_fabric_at_jamming") + " (C* = " + paper("coordination_at_jamming") +
           ", phi_c = " + paper("rattlers_at_jamming") + ")",
       reference("isotropic_fabric_at_jamming"), true, jamming_fabric_cell},
      {"B^min (at jamming)", "", paper("bulk_modulus_min"), reference("bulk_modulus_min"), true,
       minimum_bulk},
      {"g3 (Eq. (Fveqn))", "", paper("g3"), reference("g3"), true, g3},
      {"C0 = C* at jamming", "", paper("coordination_at_jamming"),
       reference("coordination_at_jamming"), true, fitted("compression_branch", "C0")},
      {"phi_c (rattlers at jamming)", "", paper("rattlers_at_jamming"),
       reference("rattlers_at_jamming"), true, fitted("compression_branch", "phi_c")},
      {"s_dev^max at nu = 0.711", "", paper("stress_ratio_max_0711"),
       reference("stress_ratio_max_0711"), true,
       at_nu(0.711, "stress_ratio_evolution", "s_dev_max", &ShearEvolution::stress_ratio_max)},
      {"s_dev peak at nu = 0.711 (measured)", "", "", std::nullopt, false,
       shape_at(0.711, false, true)},
      {"s_dev plateau at nu = 0.711 (measured)", "", "", std::nullopt, false,
       shape_at(0.711, false, false)},
      {"F_dev^max at nu = 0.711", "", paper("deviatoric_fabric_max_0711"),
       reference("deviatoric_fabric_max_0711"), true,
       at_nu(0.711, "deviatoric_fabric_evolution", "F_dev_max",
             &ShearEvolution::deviatoric_fabric_max)},
      {"F_dev^max at nu = 0.706", "", paper("deviatoric_fabric_max_0706") + " (Fig. LONG)",
       reference("deviatoric_fabric_max_0706"), true,
       at_nu(0.706, "deviatoric_fabric_evolution", "F_dev_max",
             &ShearEvolution::deviatoric_fabric_max)},
      {"F_dev peak at nu = 0.706 (measured)", "", "", std::nullopt, false,
       shape_at(0.706, true, true)},
      {"F_dev plateau at nu = 0.706 (measured)", "", "", std::nullopt, false,
       shape_at(0.706, true, false)},
      // The paper's beta_F come from its Refs' relations, not from a fit it shows
      // (docs/paper_notes.md, beta_F).
      {"beta_F at nu = 0.711", "", paper("fabric_rate_0711") + " (Refs.' relations)",
       reference("fabric_rate_0711"), true,
       at_nu(0.711, "deviatoric_fabric_evolution", "beta_F", &ShearEvolution::fabric_rate)},
      {"beta_F at nu = 0.706", "", paper("fabric_rate_0706") + " (Fig. LONG, Refs.' relations)",
       reference("fabric_rate_0706"), true,
       at_nu(0.706, "deviatoric_fabric_evolution", "beta_F", &ShearEvolution::fabric_rate)},
  };
  std::vector<ComparisonRow> rows;
  for (const Quantity& q : quantities)
    for (const Calibration& c : calibrations) {
      const Cell cell = q.cell(c);
      // Not reported by this calibration (a row beside a quantity that it does not compute).
      if (!cell.value && (cell.text.empty() || !q.counted)) continue;
      ComparisonRow row{q.name,       to_string(c.mode), cell.value,   cell.error,
                        cell.text,    cell.held,         q.counted,    q.paper_table,
                        q.paper_text, q.reference,       std::string()};
      if (cell.held)
        row.verdict = "input";
      else if (cell.value && q.reference)
        row.verdict = paper_verdict(*cell.value, cell.error.value_or(0.0), *q.reference);
      rows.push_back(row);
    }
  return rows;
}

std::string agreement_count(const std::vector<ComparisonRow>& rows) {
  std::vector<std::string> order;
  std::map<std::string, std::pair<int, int>> count;  // (agree, compared) per calibration
  for (const ComparisonRow& r : rows) {
    if (std::find(order.begin(), order.end(), r.calibration) == order.end())
      order.push_back(r.calibration);
    if (!r.counted || r.held || !r.value || !r.reference) continue;
    ++count[r.calibration].second;
    count[r.calibration].first += r.verdict == "yes";
  }
  std::ostringstream out;
  out << "Agree with the paper (within twice the combined standard error, or 10 % where the "
         "paper writes ≈; inputs not counted):";
  for (const std::string& name : order)
    out << " " << name << " " << count[name].first << " of " << count[name].second
        << (name == order.back() ? "." : ";");
  return out.str();
}

std::string comparison_markdown(const std::vector<ComparisonRow>& rows) {
  std::vector<std::string> calibrations, quantities;
  std::map<std::pair<std::string, std::string>, const ComparisonRow*> cell;
  for (const ComparisonRow& r : rows) {
    if (std::find(calibrations.begin(), calibrations.end(), r.calibration) == calibrations.end())
      calibrations.push_back(r.calibration);
    if (std::find(quantities.begin(), quantities.end(), r.quantity) == quantities.end())
      quantities.push_back(r.quantity);
    cell[{r.quantity, r.calibration}] = &r;
  }
  std::ostringstream out;
  out << "| quantity |";
  for (const auto& c : calibrations) out << " " << c << " (± standard error) | agrees |";
  out << " paper, Table moduli_param | paper, text |\n|---|";
  for (std::size_t i = 0; i < calibrations.size(); ++i) out << "---|---|";
  out << "---|---|\n";
  for (const std::string& q : quantities) {
    const ComparisonRow* any = nullptr;
    out << "| " << q << " |";
    for (const auto& c : calibrations) {
      const auto it = cell.find({q, c});
      if (it == cell.end()) {
        out << " | |";
        continue;
      }
      any = it->second;
      out << " " << any->fitted << " | " << any->verdict << " |";
    }
    out << " " << (any ? any->paper_table : "") << " | " << (any ? any->paper_text : "") << " |\n";
  }
  out << "\n" << agreement_count(rows) << "\n";
  return out.str();
}

std::string comparison_csv(const std::vector<ComparisonRow>& rows) {
  const auto quote = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  const auto number = [](std::optional<double> x) {
    if (!x) return std::string();
    std::ostringstream out;
    out << std::setprecision(17) << *x;
    return out.str();
  };
  std::ostringstream out;
  out << "quantity,calibration," << column::value.name << "," << column::standard_error.name
      << ",fitted,held,counted,paper_table,paper_text,paper_value,paper_error,paper_approximate,"
         "paper_high,verdict\n";
  for (const auto& r : rows) {
    const auto& p = r.reference;
    out << quote(r.quantity) << "," << quote(r.calibration) << "," << number(r.value) << ","
        << number(r.standard_error) << "," << quote(r.fitted) << "," << (r.held ? 1 : 0) << ","
        << (r.counted ? 1 : 0) << "," << quote(r.paper_table) << "," << quote(r.paper_text) << ","
        << (p ? number(p->value) : "") << "," << (p ? number(p->error) : "") << ","
        << (p ? (p->approximate ? "1" : "0") : "") << "," << (p ? number(p->high) : "") << ","
        << quote(r.verdict) << "\n";
  }
  return out.str();
}

}  // namespace anisogran::model
