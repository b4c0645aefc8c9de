// The start every tool that reads a packing state shares (compress, shear, relax, probe, measure),
// so that each main says only what its tool does: the outputs planned and checked before
// anything is read, the --in state read (and, where the tool offers it, perturbed), the scene it
// runs under, the run's inputs and provenance; and run-time failures that name --in.
#pragma once

#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/output_plan.hpp"
#include "core/provenance.hpp"
#include "core/state.hpp"
#include "scene/scene.hpp"

namespace anisogran {

struct PerturbationCommandLine;

struct StateInput {
  PackingState state;
  Scene scene;  // --scene if given, else the one stored in the state
  // --in and, when given, --scene: the files the provenance and a checkpoint's identity hash.
  std::vector<std::string> inputs;
  Provenance provenance;
};

// Registers --in and --scene with `plan`, which holds the tool's outputs, checks it (UsageError
// before anything is read), reads --in, applies `perturbation` when given, and finds the scene.
// The tool's name is the app's.
StateInput read_state_input(const CLI::App& app, int argc, char** argv, const CommonOptions& common,
                            OutputPlan& plan,
                            const PerturbationCommandLine* perturbation = nullptr);

// Runs work() and returns what it returns; a run-time Error it throws is thrown again naming the
// input file ("in.h5: ..."), so that every run-time failure says which file it came from. A
// UsageError (a command-line problem found with the input, exit 2) and an Interrupted (exit
// kInterruptedExitCode) pass as they are.
template <typename Work>
auto naming_input(const std::string& input, Work&& work) -> decltype(work()) {
  try {
    return work();
  } catch (const Interrupted&) {
    throw;
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw Error(input + ": " + e.what());
  }
}

}  // namespace anisogran
