// Checkpoints of long runs (compress, shear, relax): a run hands its safe points, the moments
// between time steps where it can be continued from, to a Checkpoints object, which saves the
// engine state (engine/simulation.hpp), the protocol's loop variables (the cursor) and the series
// recorded so far every `interval` seconds of wall time, and once more when SIGINT or SIGTERM
// asks the run to stop (it then throws Interrupted). A run resumed from a checkpoint continues
// bit for bit as the saved one would have. The file format lives in protocols/checkpoint_file.hpp;
// this header knows nothing about files.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/series.hpp"
#include "engine/simulation.hpp"

namespace anisogran {

// From now on SIGINT and SIGTERM no longer end the process: they ask the running protocol to
// stop at its next safe point (a second signal of the same kind ends the process at once).
void stop_at_signals();
bool stop_requested();

// Steps between safe points inside a path or a relaxation: the longest a signal waits.
inline constexpr std::int64_t kStepsBetweenSafePoints = 100;

// The protocol's loop variables by name ("shear.stop", "relax.steps", ...), saved with the
// engine state. Every value is a double; counters below 2^53 are exact.
using Cursor = std::map<std::string, double>;

struct SavedRun {
  EngineState engine;
  Cursor cursor;
  std::optional<Series> series;  // absent for runs that record none (relax)
  // Files the run wrote before the checkpoint (snapshots): a resumed run does not write them
  // again, so it only resumes while they all exist.
  std::vector<std::string> written;
};

class Checkpoints {
 public:
  using Save = std::function<void(const SavedRun&)>;

  // No checkpoints: safe_point() only honours a stop request (with nothing saved).
  Checkpoints() = default;
  // Saves through `save` every interval_seconds (> 0) of wall time.
  Checkpoints(double interval_seconds, Save save);

  // The cursor of the running protocol; protocols set their variables here before each safe
  // point and erase them when they are done.
  Cursor cursor;
  // The series the protocol is recording (saved with it), or null.
  const Series* series = nullptr;
  // Records a file the run has written (a snapshot), saved with the next checkpoints.
  void wrote(const std::string& path) { written_.push_back(path); }

  // A saved run to continue from, given by the tool before the protocol starts.
  void resume_from(SavedRun saved) { resume_ = std::move(saved); }
  // If a saved run is pending: restores the engine into `simulation`, the cursor and (when
  // given) the series, consumes it and returns true.
  bool resume_into(Simulation& simulation, Series* recorded = nullptr);

  // A safe point: saves if the interval has passed since the last save (or the start), and when
  // a stop was requested saves and throws Interrupted (core/types.hpp).
  void safe_point(const Simulation& simulation);

  std::int64_t saves() const { return saves_; }

 private:
  void save(const Simulation& simulation);

  std::optional<double> interval_seconds_;
  Save save_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  std::optional<SavedRun> resume_;
  std::vector<std::string> written_;
  std::int64_t saves_ = 0;
};

// Follows the simulation's strain path to its end with a safe point every
// kStepsBetweenSafePoints steps (the same steps as Simulation::advance_path).
void advance_path(Simulation& simulation, Checkpoints* checkpoints);

}  // namespace anisogran
