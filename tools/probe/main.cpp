// probe: DEM strain probes of a relaxed packing and the elastic moduli (section 4 of the paper).
//   probe --in relaxed.h5 --mode isotropic --amplitudes 1e-7,1e-6,1e-5,1e-4 --signs +,- --out p.h5
//   probe --in relaxed.h5 --mode deviatoric --amplitudes 1e-6,1e-4 --load-unload --out elas.h5
//         --series elas_path.h5
//   probe --in relaxed.h5 --moduli --amplitude 1e-6 --out moduli.h5
#include <chrono>
#include <cmath>
#include <sstream>

#include "app/command_line.hpp"
#include "app/tool.hpp"
#include "core/series.hpp"
#include "probes/probe_table.hpp"
#include "protocols/progress.hpp"

namespace {

using namespace anisogran;

// CLI11's PositiveNumber names a range up to DBL_MAX; this names what is wrong instead.
const CLI::Validator kPositiveStrain(
    [](std::string& word) -> std::string {
      double value = 0;
      if (!CLI::detail::lexical_cast(word, value) || !(value > 0) || !std::isfinite(value))
        return "amplitude " + word + " must be a positive strain (the sign goes in --signs)";
      return {};
    },
    "POSITIVE");

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// --moduli: the four DEM probes and, unless skipped, the linear response of the reference; the
// table and the summary lines.
Series probe_moduli_table(const StrainProbe& probe, const Scene& scene, double amplitude,
                          bool with_linear_response, const std::string& input,
                          std::ostringstream& summary) {
  const auto dem_start = std::chrono::steady_clock::now();
  const ProbeModuli dem = naming_input(input, [&] { return probe_moduli(probe, amplitude); });
  summary << "probe: DEM (4 probes, " << seconds_since(dem_start)
          << " s): B = " << dem.central.bulk_modulus
          << ", A1 = " << dem.central.first_anisotropy_modulus
          << ", A2 = " << dem.central.second_anisotropy_modulus
          << ", Goct = " << dem.central.octahedral_shear_modulus
          << (dem.contacts_changed() ? " (contacts changed: beyond the elastic limit)" : "");
  if (!with_linear_response) return moduli_table(probe, dem, nullptr);
  const auto linear_start = std::chrono::steady_clock::now();
  const LinearResponse linear = naming_input(
      input, [&] { return linear_response(probe.reference(), probe.reference_contacts(), scene); });
  // The readings of the table's (and the DEM line's) moduli: delta sigma_dev projected onto the
  // shear path (the magnitude reading is in the table's magnitude_ columns).
  const ElasticModuli& projected = linear.path_projected;
  summary << "\nprobe: linear response (" << seconds_since(linear_start)
          << " s): B = " << projected.bulk_modulus
          << ", A1 = " << projected.first_anisotropy_modulus
          << ", A2 = " << projected.second_anisotropy_modulus
          << ", Goct = " << projected.octahedral_shear_modulus;
  return moduli_table(probe, dem, &linear);
}

// --mode with --amplitudes and --signs: one probe (or load-unload probe) per amplitude and sign,
// in the order given; a probe that did not relax is reported on stderr and kept in the table.
Series probe_response_table(const StrainProbe& probe, ProbeMode mode,
                            const std::vector<double>& amplitudes,
                            const std::vector<std::string>& signs, bool load_unload,
                            SeriesRecorder* path_recorder, const CommonOptions& common) {
  std::vector<ProbeResult> results;
  for (double a : amplitudes)
    for (const std::string& sign : signs) {
      const double strain = sign == "-" ? -a : a;
      results.push_back(load_unload ? probe.load_unload(mode, strain, path_recorder)
                                    : probe.probe(mode, strain, path_recorder));
      if (results.back().loading.relaxation.stopped_by == RelaxStop::step_limit)
        info(common, "probe: warning: the probe of " + std::to_string(strain) +
                         " did not relax: " + describe(results.back().loading.relaxation));
    }
  return probe_table(probe, results);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Probe a relaxed packing with small isotropic (3 delta eps_v = a) or deviatoric\n"
      "(delta eps_dev = a, E ~ diag(-1,+1,0)) strains and report the relaxed response,\n"
      "or the moduli B, A1, A2, Goct from four probes (+-a each) and linear response.",
      "probe"};
  CommonOptions common;
  ProbeOptions options;
  RelaxCommandLine relax_line;
  relax_line.method_word = to_string(options.relax_method);
  relax_line.criteria = options.relax_criteria;
  std::string mode_word;
  std::vector<double> amplitudes;
  std::vector<std::string> signs{"+"};
  bool load_unload = false, moduli = false, skip_linear_response = false;
  double amplitude = 0, rate = 0;
  std::string series_path, csv_path;
  add_common_options(app, common, Needs::in | Needs::out | Needs::scene);
  auto* mode_option = app.add_option("--mode", mode_word, "probe: isotropic or deviatoric")
                          ->check(CLI::IsMember({"isotropic", "deviatoric"}));
  auto* amplitudes_option =
      app.add_option("--amplitudes", amplitudes, "amplitudes a > 0, e.g. 1e-7,1e-6,1e-5")
          ->delimiter(',')
          ->check(kPositiveStrain);
  auto* signs_option = app.add_option("--signs", signs, "signs of the strain: +, - or +,-")
                           ->delimiter(',')
                           ->check(CLI::IsMember({"+", "-"}))
                           ->capture_default_str();
  auto* load_unload_option =
      app.add_flag("--load-unload", load_unload,
                   "after each probe apply the opposite strain back to the reference box, relax "
                   "and report the residual change");
  auto* moduli_option = app.add_flag("--moduli", moduli,
                                     "four probes (isotropic and deviatoric, +-a): B, A1, A2, "
                                     "Goct, with the linear-response moduli beside them");
  auto* amplitude_option = app.add_option("--amplitude", amplitude, "amplitude a of --moduli")
                               ->check(kPositiveStrain)
                               ->needs(moduli_option);
  app.add_flag("--no-linear-response", skip_linear_response,
               "--moduli without the linear-response columns (e.g. for a marginal network)")
      ->needs(moduli_option);
  for (auto* probe_only : {mode_option, amplitudes_option, signs_option, load_unload_option})
    moduli_option->excludes(probe_only);
  auto* rate_option = app.add_option("--rate", rate,
                                     "rate of the applied strain, d(3 eps_v)/dt or d(eps_dev)/dt "
                                     "[1/s]; default: a over --probe-steps time steps")
                          ->check(positive_number());
  app.add_option("--probe-steps", options.probe_steps,
                 "time steps over which the strain is applied (rate a / (steps dt))")
      ->check(positive_number())
      ->excludes(rate_option)
      ->capture_default_str();
  app.add_option("--series", series_path, "P*, sigma*_dev, ... along every probe's path (HDF5)")
      ->excludes(moduli_option);
  app.add_option("--csv", csv_path, "the output table as CSV");
  add_relax_options(app, relax_line);
  add_simulation_options(app, options.simulation);
  app.callback([&] {
    if (!moduli && (!*mode_option || !*amplitudes_option))
      throw CLI::RequiredError("--mode and --amplitudes (or --moduli with --amplitude)");
    if (moduli && !*amplitude_option) throw CLI::RequiredError("--amplitude (with --moduli)");
  });
  return run_tool_main(app, argc, argv, [&] {
    OutputPlan plan;
    plan.output("--out", common.out).text_output("--csv", csv_path).output("--series", series_path);
    const StateInput input = read_state_input(app, argc, argv, common, plan);
    if (moduli && !skip_linear_response && input.scene.tangential)  // before any probe runs
      throw Error(common.in + ": probe --moduli: the scene '" + input.scene.name +
                  "' has a tangential law, whose linear response is not computed (no sticking "
                  "tangential stiffness or rotations in it, docs/contact_laws.md); give "
                  "--no-linear-response for the DEM moduli alone");
    options.relax_method = relax_line.method();
    options.relax_criteria = relax_line.criteria;
    if (*rate_option) options.strain_rate = rate;
    // Steps of all probes so far (a slow load-unload probe runs for minutes at the paper's
    // size), their rate, every 30 s in a log (unless --quiet). Each probe starts a simulation
    // at the reference's step, so the count adds the steps since the last call.
    Progress progress("probe", 0, common.quiet);
    std::int64_t probe_steps_done = 0, last_step = -1;
    options.progress = [&](const Simulation& running) {
      if (last_step >= 0 && running.step() > last_step)
        probe_steps_done += running.step() - last_step;
      last_step = running.step();
      progress.update(probe_steps_done);
    };

    // Every run-time failure below names the input.
    const StrainProbe probe =
        naming_input(common.in, [&] { return StrainProbe(input.state, input.scene, options); });
    info(common, "probe: reference relaxed: " + describe(probe.reference_relaxation()));
    std::ostringstream summary;
    SeriesRecorder path = probe_path_recorder();
    SeriesRecorder* path_recorder = series_path.empty() ? nullptr : &path;
    const Series table = moduli
                             ? probe_moduli_table(probe, input.scene, amplitude,
                                                  !skip_linear_response, common.in, summary)
                             : probe_response_table(probe, parse_probe_mode(mode_word), amplitudes,
                                                    signs, load_unload, path_recorder, common);
    if (!moduli) summary << "probe: " << table.rows() << " " << mode_word << " probes";
    write_series_hdf5(common.out, table, input.provenance);
    if (!csv_path.empty()) write_series_csv(csv_path, table);
    if (path_recorder) write_series_hdf5(series_path, path.series(), input.provenance);
    summary << "\nprobe: wrote " << common.out;
    info(common, summary.str());
  });
}
