#include "app/checkpoint_command_line.hpp"

#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "app/cli.hpp"
#include "app/output_plan.hpp"
#include "core/atomic_file.hpp"
#include "core/provenance.hpp"

namespace anisogran {

std::string run_identity(const CLI::App& app, const std::vector<std::string>& inputs) {
  static const std::set<std::string> neutral{"--resume", "--checkpoint-interval", "--threads",
                                             "--quiet", "--help"};
  std::ostringstream text;
  text << app.get_name() << '\n';
  for (const CLI::Option* option : app.get_options()) {
    const std::string name = option->get_name();
    if (neutral.count(name) || option->count() == 0) continue;
    text << name;
    for (const std::string& value : option->results()) text << ' ' << value;
    text << '\n';
  }
  for (const std::string& input : inputs) text << sha256_file(input) << '\n';
  return sha256_bytes(text.str());
}

void CheckpointCommandLine::add_options(CLI::App& app) {
  app.add_option("--checkpoint-interval", interval_seconds,
                 "seconds of wall time between checkpoints <out>.checkpoint.h5 (0: none)")
      ->check(non_negative_number())
      ->capture_default_str();
  app.add_flag("--resume", resume,
               "continue from <out>.checkpoint.h5 if there is one (else start from the beginning)");
}

Checkpoints CheckpointCommandLine::start(const CLI::App& app, const std::string& out,
                                         const std::vector<std::string>& inputs) const {
  const std::string path = checkpoint_path(out);
  const std::string identity = run_identity(app, inputs);
  std::optional<SavedRun> pending;
  if (resume && std::filesystem::exists(path)) {
    pending = read_checkpoint(path, identity);
    for (const std::string& file : pending->written)
      if (!std::filesystem::exists(file)) {
        std::cerr << app.get_name() << ": " << path << ": not resumed: " << file
                  << ", written before the checkpoint, is gone; starting from the beginning\n";
        pending.reset();
        break;
      }
  }
  stop_at_signals();
  Checkpoints checkpoints = interval_seconds > 0
                                ? Checkpoints(interval_seconds,
                                              [path, identity](const SavedRun& saved) {
                                                write_checkpoint(path, identity, saved);
                                              })
                                : Checkpoints();
  if (pending) checkpoints.resume_from(std::move(*pending));
  return checkpoints;
}

void CheckpointCommandLine::plan(OutputPlan& plan, const std::string& out) const {
  plan.output("--out (its checkpoint)", checkpoint_path(out));
}

void CheckpointCommandLine::finish(const std::string& out, const OutputPlan& plan) const {
  const std::string checkpoint = checkpoint_path(out);
  // check() refused a checkpoint path on an input; this guards the clean-up all the same.
  // Removed once the run's outputs are on disk (a failure before leaves it to resume from).
  if (!plan.is_input(checkpoint))
    after_commit([checkpoint] {
      std::error_code ignored;
      std::filesystem::remove(checkpoint, ignored);
    });
  for (const std::string& output : plan.outputs())  // the checkpoint among them
    remove_stale_temporaries(output, plan.inputs());
}

}  // namespace anisogran
