#include "engine/checkpoint.hpp"

#include <algorithm>
#include <csignal>

namespace anisogran {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void request_stop(int signal_number) {
  if (g_stop_signal == signal_number) {  // asked twice: stop now
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
  g_stop_signal = signal_number;
}

}  // namespace

void stop_at_signals() {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal_number, &action, nullptr);
  }
}

bool stop_requested() { return g_stop_signal != 0; }

Checkpoints::Checkpoints(double interval_seconds, Save save)
    : interval_seconds_(interval_seconds), save_(std::move(save)) {
  if (!(interval_seconds > 0)) throw Error("checkpoints: the interval must be > 0 s");
}

bool Checkpoints::resume_into(Simulation& simulation, Series* recorded) {
  if (!resume_) return false;
  simulation.restore(resume_->engine);
  cursor = resume_->cursor;
  written_ = resume_->written;
  if (recorded) {
    if (!resume_->series) throw Error("checkpoint: the saved run has no series");
    *recorded = *resume_->series;
  }
  resume_.reset();
  return true;
}

void Checkpoints::save(const Simulation& simulation) {
  if (!save_) return;
  SavedRun saved{simulation.engine_state(), cursor, std::nullopt, written_};
  if (series) saved.series = *series;
  save_(saved);
  ++saves_;
  last_ = std::chrono::steady_clock::now();
}

void Checkpoints::safe_point(const Simulation& simulation) {
  if (stop_requested()) {
    save(simulation);
    throw Interrupted(save_
                          ? "interrupted by a signal at step " + std::to_string(simulation.step()) +
                                "; checkpoint written, continue with --resume"
                          : "interrupted by a signal at step " + std::to_string(simulation.step()) +
                                " (no checkpoint)");
  }
  if (!interval_seconds_) return;
  const std::chrono::duration<double> since = std::chrono::steady_clock::now() - last_;
  if (since.count() >= *interval_seconds_) save(simulation);
}

void advance_path(Simulation& simulation, Checkpoints* checkpoints) {
  if (!checkpoints) {
    simulation.advance_path();
    return;
  }
  while (const std::int64_t left = simulation.path_steps_left()) {
    checkpoints->safe_point(simulation);
    simulation.advance(std::min(left, kStepsBetweenSafePoints));
  }
}

}  // namespace anisogran
