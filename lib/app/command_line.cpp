#include "app/command_line.hpp"

#include <cmath>
#include <sstream>

#include "app/cli.hpp"
#include "app/output_plan.hpp"
#include "core/atomic_file.hpp"
#include "core/state_io.hpp"
#include "interchange/state_output.hpp"
#include "packing/perturbation.hpp"
#include "protocols/recorder.hpp"

namespace anisogran {

void add_relax_options(CLI::App& app, RelaxCommandLine& relax) {
  app.add_option("--relax-method", relax.method_word,
                 "relaxation: damped (the scene's dynamics), fire (FIRE minimisation) or "
                 "hybrid (damped down to --switch-kinetic-ratio, then FIRE)")
      ->check(CLI::IsMember({"damped", "fire", "hybrid"}))
      ->capture_default_str();
  app.add_option("--switch-kinetic-ratio", relax.criteria.switch_kinetic_ratio,
                 "hybrid: the scene's dynamics until E_kin/E_el is below this, then FIRE")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--relax-time-step-fraction", relax.criteria.time_step_fraction,
                 "damped phase: time step as a fraction of the smallest pair's contact duration "
                 "(0: the scene's step; at most " +
                     exact_number(kMaximumRelaxTimeStepFraction) + ")")
      ->check(CLI::Range(0.0, kMaximumRelaxTimeStepFraction))
      ->capture_default_str();
  app.add_option("--kinetic-tolerance", relax.criteria.kinetic_ratio,
                 "equilibrium when E_kin/E_el is below this ...")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--force-tolerance", relax.criteria.force_ratio,
                 "... and max|f_i| / mean contact force is below this")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--reference-overlap", relax.criteria.reference_overlap,
                 "floor of both denominators below jamming: a contact at this overlap / <r>")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--max-relax-steps", relax.criteria.max_steps,
                 "give up relaxing after this many steps")
      ->check(positive_number())
      ->capture_default_str();
  app.add_option("--check-interval", relax.criteria.check_interval,
                 "steps between two checks of the equilibrium criterion")
      ->check(positive_number())
      ->capture_default_str();
}

void PerturbationCommandLine::add_options(CLI::App& app) {
  app.add_option("--perturb-velocities", relative,
                 "add this times the rms velocity component, times a standard normal number, to "
                 "every velocity before the run (the run's reproducibility; 0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--perturb-seed", seed, "seed of --perturb-velocities")->capture_default_str();
}

void PerturbationCommandLine::apply(PackingState& state, const std::string& file) const {
  try {
    perturb_velocities(state.particles, relative, seed);
  } catch (const Error& error) {
    throw Error("--perturb-velocities " + exact_number(relative) + " on " + file + ": " +
                error.what());
  }
}

void add_simulation_options(CLI::App& app, SimulationOptions& simulation) {
  app.add_option_function<double>(
         "--skin", [&simulation](double skin) { simulation.skin_in_mean_radii = skin; },
         "Verlet skin of the neighbour list in mean radii <r> (speed only)")
      ->check(positive_number())
      ->default_str(exact_number(SimulationOptions::kListSkin) + " (list), " +
                    exact_number(SimulationOptions::kClusterSkin) + " (cluster)");
  app.add_option_function<std::string>(
         "--pair-layout",
         [&simulation](const std::string& layout) {
           simulation.pair_layout = layout == "cluster" ? PairLayout::cluster : PairLayout::list;
         },
         "where the normal forces are summed: list, or cluster (SIMD registers, for a "
         "frictionless scene of a law with a lane form on a processor with AVX-512; else "
         "list); speed only, another summation order")
      ->check(CLI::IsMember({"list", "cluster"}))
      ->default_str("list");
}

std::pair<double, std::string> parse_value_equals_file(const std::string& word,
                                                       const std::string& option) {
  const auto equals = word.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == word.size())
    throw UsageError(option + " '" + word + "': expected VALUE=FILE, e.g. 0.70=state.h5");
  const std::string number = word.substr(0, equals);
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != number.size() || !std::isfinite(value))
    throw UsageError(option + " '" + word + "': '" + number + "' is not a finite number");
  return {value, word.substr(equals + 1)};
}

void RunOutputs::add_options(CLI::App& app, const std::string& snapshot_help) {
  app.add_option("--snapshot", snapshot_words, snapshot_help);
  app.add_option("--series", series, "series of measurements along the run (HDF5)");
  app.add_option("--csv", csv, "the same series as CSV");
}

std::map<double, std::string> RunOutputs::snapshots() const {
  std::map<double, std::string> files;
  for (const auto& word : snapshot_words) {
    auto [value, file] = parse_value_equals_file(word, "--snapshot");
    if (!files.emplace(value, file).second)
      throw UsageError("--snapshot '" + word + "': a second snapshot at the same value (" +
                       files.at(value) + ")");
  }
  return files;
}

void RunOutputs::plan(OutputPlan& plan) const {
  snapshots();  // a malformed word or two snapshots at one value: refused before any reading
  plan_state_output(plan, "--out", state);
  plan.output("--series", series).text_output("--csv", csv);
  for (const auto& word : snapshot_words)
    plan_state_output(plan, "--snapshot " + word,
                      parse_value_equals_file(word, "--snapshot").second);
}

void RunOutputs::write_snapshot(double value, PackingState snapshot,
                                const Provenance& provenance) const {
  snapshot.provenance = provenance;
  // On disk at once: a checkpoint after it names it, and a resume needs it (removed all the same
  // if the run fails, with its other outputs).
  const WriteAtOnce at_once(WriteAtOnce::OnFailure::remove);
  write_state_and_sidecar(snapshots().at(value), snapshot);
}

void RunOutputs::write(PackingState final_state, const Series& run_series,
                       const Provenance& provenance) const {
  Provenance recorded = provenance;
  recorded.run_record.merge(path_run_record(run_series));
  final_state.provenance = recorded;
  write_state_and_sidecar(state, final_state);
  if (!series.empty()) write_series_hdf5(series, run_series, recorded);
  if (!csv.empty()) write_series_csv(csv, run_series);
}

}  // namespace anisogran
