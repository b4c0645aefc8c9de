// Command-line pieces shared by the simulating tools (compress, relax, shear, probe), so each
// option is spelled, documented and checked in one place.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/series.hpp"
#include "core/state.hpp"
#include "engine/relax.hpp"
#include "engine/simulation.hpp"

namespace anisogran {

class OutputPlan;

struct RelaxCommandLine {
  std::string method_word = "damped";
  RelaxCriteria criteria;
  RelaxMethod method() const { return parse_relax_method(method_word); }
};

// --relax-method, --kinetic-tolerance, --force-tolerance, --reference-overlap, --max-relax-steps,
// --check-interval: the equilibrium criterion of engine/relax.hpp.
void add_relax_options(CLI::App& app, RelaxCommandLine& relax);

// --perturb-velocities, --perturb-seed (packing/perturbation.hpp): a seeded perturbation of the
// input's velocities before the run, to measure how well the run defines its outcome.
struct PerturbationCommandLine {
  double relative = 0;  // of the rms velocity component; 0: none
  std::uint64_t seed = 1;
  void add_options(CLI::App& app);
  // Perturbs `state`, read from `file`; throws Error naming the option and the file.
  void apply(PackingState& state, const std::string& file) const;
};

// --skin: the neighbour list's Verlet skin, and --pair-layout: where pass 1 runs
// (engine/simulation.hpp), speed knobs.
void add_simulation_options(CLI::App& app, SimulationOptions& simulation);

// "0.70=state.h5" -> (0.70, "state.h5"); throws UsageError naming the option and the word.
std::pair<double, std::string> parse_value_equals_file(const std::string& word,
                                                       const std::string& option);

// What a simulating tool writes: the final state (--out), its series (--series HDF5, --csv)
// and snapshot states (--snapshot VALUE=FILE, VALUE a point of the tool's path).
struct RunOutputs {
  std::string state;
  std::string series;
  std::string csv;
  std::vector<std::string> snapshot_words;

  // --series, --csv, --snapshot (--out is a common option: pass its variable as `state`).
  void add_options(CLI::App& app, const std::string& snapshot_help);
  // The snapshot values and files; throws Error on a malformed word.
  std::map<double, std::string> snapshots() const;
  // Registers --out, --series, --csv and every --snapshot file (UsageError on a malformed word
  // or on two snapshots at the same value).
  void plan(OutputPlan& plan) const;
  void write_snapshot(double value, PackingState snapshot, const Provenance& provenance) const;
  void write(PackingState final_state, const Series& run_series,
             const Provenance& provenance) const;
};

}  // namespace anisogran
