// predict: integrates the incremental model, Eq. (delevolutionprop), along a
// strain path from a measured or a given initial state; or, with --moduli-at,
// evaluates the moduli relations at given states (docs/model.md).
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "app/cli.hpp"
#include "core/atomic_file.hpp"
#include "app/output_plan.hpp"
#include "core/provenance.hpp"
#include "core/series.hpp"
#include "model/incremental.hpp"
#include "model/moduli_at_states.hpp"
#include "model/parameters.hpp"

using namespace anisogran;

namespace {

// The columns of --in, in the order of model::ModelState.
const std::array<Column, 5> kInitialColumns{
    column::scaled_pressure, column::scaled_deviatoric_stress, column::deviatoric_fabric,
    column::isotropic_fabric, column::volume_fraction};

// The initial state from a one-row measurement series (measure --out).
model::ModelState measured_initial_state(const std::string& path) {
  const model::SourcedSeries measured{path, read_series_hdf5(path)};
  if (measured.series.rows() != 1)
    throw Error(path + ": " + std::to_string(measured.series.rows()) +
                " rows, expected one (a measurement of the initial state)");
  const auto value = [&](const Column& name) { return model::checked_column(measured, name)[0]; };
  return {value(kInitialColumns[0]), value(kInitialColumns[1]), value(kInitialColumns[2]),
          value(kInitialColumns[3]), value(kInitialColumns[4])};
}

// The s_dev^max, F_dev^max and beta_F given on the command line, each replacing the fitted one.
struct EvolutionOverrides {
  std::optional<double> stress_ratio_max, fabric_max, fabric_rate;
};

// The parameters of Eq. (delevolutionprop) at the initial volume fraction. The overrides apply
// first, so that the nu-relations of the evolution are not needed when all three are given.
model::IncrementalParameters parameters_at(model::ModelParameters used,
                                           const model::ModelState& initial,
                                           const EvolutionOverrides& overrides) {
  if (overrides.stress_ratio_max && overrides.fabric_max && overrides.fabric_rate) {
    used.stress_ratio_max_vs_nu.reset();
    used.evolution = {{initial.volume_fraction, *overrides.stress_ratio_max, *overrides.fabric_max,
                       *overrides.fabric_rate}};
  }
  model::IncrementalParameters parameters =
      model::incremental_parameters(used, initial.volume_fraction);
  if (overrides.stress_ratio_max)
    parameters.evolution.stress_ratio_max = *overrides.stress_ratio_max;
  if (overrides.fabric_max) parameters.evolution.deviatoric_fabric_max = *overrides.fabric_max;
  if (overrides.fabric_rate) parameters.evolution.fabric_rate = *overrides.fabric_rate;
  return parameters;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Predict stress and fabric along a strain path with Eq. (delevolutionprop)",
               "predict"};
  CommonOptions options;
  add_common_options(app, options, static_cast<int>(Needs::out));
  std::string parameters_path, path_text, csv, moduli_at;
  model::ModelState initial;
  model::IntegrationOptions integration;
  double stress_ratio_max = 0, fabric_max = 0, fabric_rate = 0;
  auto* params = app.add_option("--params", parameters_path, "parameters YAML written by fit")
                     ->check(CLI::ExistingFile);
  bool paper_table = false;
  auto* paper = app.add_flag("--paper-table", paper_table,
                             "with --moduli-at only: use the paper's Table moduli_param (with g3 "
                             "= 1.22, (G/B)_max = 0.51, F_v^min = 4.2, F_v^alpha = 1.9) instead "
                             "of --params (a --path needs fit's compression relations too)");
  params->excludes(paper);
  auto* moduli = app.add_option("--moduli-at", moduli_at,
                                "instead of a path: Series (HDF5) of states; writes the moduli "
                                "relations at each (Eq. B, A_1/B, A_2/B, iso_GB, G/B; "
                                "docs/model.md)")
                     ->check(CLI::ExistingFile);
  std::string initial_column_list;
  for (const Column& c : kInitialColumns)
    initial_column_list += (initial_column_list.empty() ? "" : ", ") + std::string(c.name);
  auto* in = app.add_option("--in", options.in,
                            "initial state as a one-row measurement Series (HDF5) with columns " +
                                initial_column_list)
                 ->check(CLI::ExistingFile);
  std::vector<CLI::Option*> given{
      app.add_option("--initial-pressure", initial.scaled_pressure, "initial P* (>= 0)")
          ->check(non_negative_number()),
      app.add_option("--initial-deviatoric-stress", initial.scaled_deviatoric_stress,
                     "initial sigma*_dev"),
      app.add_option("--initial-deviatoric-fabric", initial.deviatoric_fabric, "initial F_dev"),
      app.add_option("--isotropic-fabric", initial.isotropic_fabric, "initial F_v (>= 0)")
          ->check(non_negative_number()),
      app.add_option("--volume-fraction", initial.volume_fraction, "initial nu (0 < nu < 1)")
          ->check(open_unit_interval())};
  for (auto* option : given) option->excludes(in);
  auto* path_option = app.add_option(
      "--path", path_text, "segments, e.g. dev:+0.4,dev:-0.8,dev:+0.4 (vol: for 3 eps_v)");
  path_option->excludes(moduli);
  in->excludes(moduli);
  for (auto* option : given) option->excludes(moduli);
  app.add_option("--steps-per-unit-strain", integration.steps_per_unit_strain,
                 "output points per unit strain (each step is refined to --tolerance)")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--tolerance", integration.tolerance,
                 "local error bound per step, relative; 0: fixed steps")
      ->check(non_negative_number())
      ->capture_default_str();
  app.add_option("--isotropy-floor", integration.isotropy_floor,
                 "floor on the reference isotropies S_sigma^I, S_F^I")
      ->check(positive_number())
      ->capture_default_str();
  auto* s_max = app.add_option("--sdev-max", stress_ratio_max, "override s_dev^max")
                    ->check(positive_number());
  auto* f_max =
      app.add_option("--fdev-max", fabric_max, "override F_dev^max")->check(positive_number());
  auto* beta = app.add_option("--beta-f", fabric_rate, "override beta_F")->check(positive_number());
  app.add_option("--csv", csv, "also write the series as CSV");
  app.parse_complete_callback([&] {
    if (!params->count() && !paper->count())
      throw CLI::RequiredError("--params (or --paper-table)");
    if (moduli->count()) return;
    // The paper's table has the moduli relations, not the compression relations (C*, phi_r)
    // that integrating a path needs.
    if (paper->count())
      throw CLI::ValidationError("--paper-table",
                                 "goes with --moduli-at only: a --path needs the compression "
                                 "relations of --params (fit --compression)");
    if (!path_option->count()) throw CLI::RequiredError("--path (or --moduli-at)");
    if (in->count()) return;
    for (auto* option : given)
      if (!option->count()) throw CLI::RequiredError(option->get_name() + " (or --in)");
  });

  return run_tool_main(app, argc, argv, [&] {
    std::vector<std::string> inputs;
    if (!parameters_path.empty()) inputs.push_back(parameters_path);
    if (!options.in.empty()) inputs.push_back(options.in);
    if (!moduli_at.empty()) inputs.push_back(moduli_at);
    OutputPlan plan;
    plan.input("--params", parameters_path).input("--in", options.in);
    plan.input("--moduli-at", moduli_at);
    plan.output("--out", options.out).text_output("--csv", csv);
    plan.check();  // before anything is read or integrated
    // The path is a command-line value: a malformed one is a usage error (exit 2).
    const auto path = [&] {
      try {
        return moduli_at.empty() ? model::parse_path(path_text) : decltype(model::parse_path("")){};
      } catch (const Error& e) {
        throw UsageError(e.what());  // parse_path's messages name --path
      }
    }();
    const model::ModelParameters fitted = parameters_path.empty()
                                              ? model::paper_table_parameters()
                                              : model::read_parameters_yaml(parameters_path);
    const std::string parameters_name =
        parameters_path.empty() ? "paper Table moduli_param" : parameters_path;

    if (!moduli_at.empty()) {
      Series series = model::moduli_at_states(fitted, {moduli_at, read_series_hdf5(moduli_at)});
      series.attributes["parameters"] = parameters_name;
      write_series_hdf5(options.out, series, make_provenance("predict", argc, argv, inputs));
      if (!csv.empty()) write_series_csv(csv, series);
      info(options, "predict: moduli at " + std::to_string(series.rows()) + " states written to " +
                        options.out);
      return;
    }

    if (!options.in.empty()) initial = measured_initial_state(options.in);
    EvolutionOverrides overrides;
    if (s_max->count()) overrides.stress_ratio_max = stress_ratio_max;
    if (f_max->count()) overrides.fabric_max = fabric_max;
    if (beta->count()) overrides.fabric_rate = fabric_rate;
    const model::IncrementalParameters parameters = parameters_at(fitted, initial, overrides);
    model::IncrementalModel incremental(parameters, integration);
    const auto points = model::integrate_path(incremental, initial, path);
    Series series = model::path_series(points);
    series.attributes["path"] = path_text;
    series.attributes["parameters"] = parameters_name;
    series.attributes["s_dev_max"] = exact_number(parameters.evolution.stress_ratio_max);
    series.attributes["F_dev_max"] = exact_number(parameters.evolution.deviatoric_fabric_max);
    series.attributes["beta_F"] = exact_number(parameters.evolution.fabric_rate);
    write_series_hdf5(options.out, series, make_provenance("predict", argc, argv, inputs));
    if (!csv.empty()) write_series_csv(csv, series);
    info(options,
         "predict: " + std::to_string(points.size()) + " points written to " + options.out);
  });
}
