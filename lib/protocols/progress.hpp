// Progress of a long run on stderr: a line rewritten in place (percent, steps/s, ETA) when
// stderr is a terminal, a plain line every `plain_interval` seconds otherwise (logs), nothing
// when quiet.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace anisogran {

class Progress {
 public:
  Progress(std::string label, std::int64_t total_steps, bool quiet, double plain_interval = 30.0);
  ~Progress();  // ends the terminal line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Cheap enough to call every few hundred steps: it prints only when due.
  void update(std::int64_t steps_done, const std::string& detail = "");

 private:
  std::string label_;
  std::int64_t total_;
  bool quiet_;
  bool terminal_;
  double plain_interval_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  bool printed_ = false;
};

}  // namespace anisogran
