// The command-line side of checkpoints (protocols/checkpoint_file.hpp): --checkpoint-interval
// and --resume for compress, shear and relax, and the identity that ties a checkpoint to its run.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "protocols/checkpoint_file.hpp"

namespace anisogran {

class OutputPlan;

// The identity of a run: the tool, every option given except those that cannot change the
// result (--resume, --checkpoint-interval, --threads, --quiet), and the SHA-256 of every
// input file. A checkpoint is only continued by a run of the same identity.
std::string run_identity(const CLI::App& app, const std::vector<std::string>& inputs);

struct CheckpointCommandLine {
  double interval_seconds = 300;  // wall time between checkpoints; 0: none
  bool resume = false;

  // --checkpoint-interval, --resume
  void add_options(CLI::App& app);
  // Registers "<out>.checkpoint.h5" as an output of the run, named "--out (its checkpoint)":
  // the run writes it and its clean-up removes it, so an input or another output on that path
  // is refused up front like any two outputs on one path (with --checkpoint-interval 0 too,
  // since finish() removes a stale one).
  void plan(OutputPlan& plan, const std::string& out) const;
  // The run's checkpoints, beside `out`: reads the pending checkpoint when --resume finds one
  // (a run with --resume and no checkpoint starts from the beginning, so a workflow may always
  // pass it); installs the stop-at-signal handler (engine/checkpoint.hpp).
  Checkpoints start(const CLI::App& app, const std::string& out,
                    const std::vector<std::string>& inputs) const;
  // After the outputs are written: removes the checkpoint of `out` and the temporaries that
  // killed runs left beside any output of `plan` (core/atomic_file.hpp); never one of its
  // inputs, whatever its name.
  void finish(const std::string& out, const OutputPlan& plan) const;
};

}  // namespace anisogran
