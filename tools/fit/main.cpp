// fit: calibrates the paper's moduli relations (Table moduli_param) and the
// shear-evolution parameters from compress, probe and shear series
// (docs/model.md), and shows them beside the paper's values.
#include <iostream>

#include "app/cli.hpp"
#include "core/atomic_file.hpp"
#include "core/atomic_text.hpp"
#include "app/output_plan.hpp"
#include "core/provenance.hpp"
#include "core/series.hpp"
#include "model/calibration.hpp"
#include "model/parameters.hpp"
#include "scene/scene.hpp"

using namespace anisogran;

int main(int argc, char** argv) {
  CLI::App app{"Fit the moduli relations (Eqs. (B)-(G)) and s_dev^max, F_dev^max, beta_F", "fit"};
  CommonOptions options;
  add_common_options(app, options, static_cast<int>(Needs::out));
  std::string compression, out_h5, table, scene;
  std::vector<std::string> moduli, shear;
  double g3 = 0;
  model::CalibrationOptions calibration_options;
  std::vector<std::string> calibrations{"paper", "ours", "free"};
  app.add_option("--compression", compression, "compression series (compress), HDF5")
      ->check(CLI::ExistingFile);
  app.add_option("--moduli", moduli, "moduli tables (probe), one per volume fraction, HDF5")
      ->check(CLI::ExistingFile);
  app.add_option("--shear", shear, "shear series (shear), one per volume fraction, HDF5")
      ->check(CLI::ExistingFile);
  app.add_option("--out-h5", out_h5, "also write the parameters as a Series (HDF5)");
  app.add_option("--table", table, "write the comparison with the paper to PREFIX.md, PREFIX.csv");
  app.add_option("--scene", scene,
                 "scene YAML of the runs: its contact law's force exponent beta (f ~ delta^beta) "
                 "sets P* ~ x^beta and Eq. (B); default: the paper's linear law, beta = 1")
      ->check(CLI::ExistingFile);
  auto* g3_option = app.add_option("--g3", g3, "fix g3 of Eq. (Fveqn) instead of fitting it")
                        ->check(positive_number());
  app.add_option("--calibrations", calibrations,
                 "calibrations to run, each in Table 1; the first one's parameters are `model`, "
                 "the ones predict uses: paper (the paper's nu_c and g3, F_v^min the jamming "
                 "fabric, path components, fits over the rise), ours (the same with our own nu_c "
                 "and g3), free (every parameter fitted; docs/model.md)")
      ->delimiter(',')
      ->check(CLI::IsMember({"paper", "ours", "free"}))
      ->capture_default_str();
  app.add_option("--max-kinetic-ratio", calibration_options.max_kinetic_ratio,
                 "equilibrium criterion: compression rows with E_kin/E_el above this are left out")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--rise-strain-limit", calibration_options.rise_strain_limit,
                 "calibrations paper, ours: s_dev^max, F_dev^max, beta_F fitted over "
                 "0 <= eps_dev <= this")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--plateau-strain-from", calibration_options.plateau_strain_from,
                 "calibrations paper, ours: the plateau of s_dev and F_dev is their mean over "
                 "eps_dev >= this")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--initial-strain-limit", calibration_options.initial_strain_limit,
                 "probed states with |eps_dev| up to this start the Eq. (iso_GB) fit")
      ->check(positive_number())
      ->capture_default_str();

  return run_tool_main(app, argc, argv, [&] {
    if (compression.empty() && moduli.empty() && shear.empty())
      throw UsageError("nothing to fit: give --compression, --moduli or --shear");
    if (g3_option->count()) calibration_options.g3 = g3;
    if (!scene.empty())
      calibration_options.pressure_exponent = load_scene(scene).normal->elastic_exponent();

    std::vector<std::string> inputs = moduli;
    inputs.insert(inputs.end(), shear.begin(), shear.end());
    if (!compression.empty()) inputs.push_back(compression);
    if (!scene.empty()) inputs.push_back(scene);
    OutputPlan plan;
    plan.input("--compression", compression).input("--scene", scene);
    for (const auto& path : moduli) plan.input("--moduli", path);
    for (const auto& path : shear) plan.input("--shear", path);
    plan.output("--out", options.out).output("--out-h5", out_h5);
    if (!table.empty()) plan.output("--table", table + ".md").output("--table", table + ".csv");
    plan.check();  // before anything is read or fitted

    const auto read = [](const std::string& path) {
      return model::SourcedSeries{path, read_series_hdf5(path)};
    };
    std::optional<model::SourcedSeries> compression_series;
    if (!compression.empty()) compression_series = read(compression);
    std::vector<model::SourcedSeries> moduli_series, shear_series;
    for (const auto& path : moduli) moduli_series.push_back(read(path));
    for (const auto& path : shear) shear_series.push_back(read(path));

    std::vector<model::Calibration> results;
    for (const std::string& name : calibrations) {
      model::CalibrationOptions o = calibration_options;
      o.mode = model::calibration_mode(name);
      try {
        results.push_back(model::calibrate(compression_series, moduli_series, shear_series, o));
      } catch (const Error& e) {
        throw Error("calibration " + name + ": " + e.what());
      }
    }
    const Provenance provenance = make_provenance("fit", argc, argv, inputs);
    const std::string yaml = model::calibration_yaml(results, provenance);
    const auto rows = model::paper_comparison(results);

    write_text_atomically(options.out, yaml);
    if (!out_h5.empty())
      write_series_hdf5(out_h5, model::calibration_series(results, yaml), provenance);
    if (!table.empty()) {
      write_text_atomically(table + ".md", model::comparison_markdown(rows));
      write_text_atomically(table + ".csv", model::comparison_csv(rows));
    }
    if (!options.quiet) {
      std::cout << model::comparison_markdown(rows);
      for (const auto& calibration : results) {
        for (const auto& selection : calibration.selections)
          std::cout << to_string(calibration.mode) << ": " << selection.relation << " ("
                    << selection.source << "): " << model::selection_text(selection) << "\n";
        for (const auto& note : calibration.notes)
          std::cout << to_string(calibration.mode) << ": note: " << note << "\n";
      }
    }
    info(options, "fit: wrote " + options.out);
  });
}
