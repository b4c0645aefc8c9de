#include "protocols/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace anisogran {

Progress::Progress(std::string label, std::int64_t total_steps, bool quiet, double plain_interval)
    : label_(std::move(label)),
      total_(total_steps),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      plain_interval_(plain_interval),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress::~Progress() {
  if (terminal_ && printed_ && !quiet_) std::cerr << "\n";
}

void Progress::update(std::int64_t steps_done, const std::string& detail) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  if (since_print < (terminal_ ? 0.5 : plain_interval_)) return;
  last_print_ = now;
  printed_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(steps_done) / elapsed : 0.0;
  std::ostringstream line;
  line << label_ << ": ";
  if (total_ > 0) {
    const double fraction = static_cast<double>(steps_done) / static_cast<double>(total_);
    char percent[16];
    std::snprintf(percent, sizeof percent, "%5.1f%%", 100.0 * fraction);
    line << percent << " ";
  }
  line << steps_done << " steps, " << static_cast<long long>(rate) << " steps/s";
  if (total_ > 0 && rate > 0)
    line << ", ETA " << static_cast<long long>(static_cast<double>(total_ - steps_done) / rate)
         << " s";
  if (!detail.empty()) line << ", " << detail;
  if (terminal_)
    std::cerr << "\r" << line.str() << "\033[K" << std::flush;
  else
    std::cerr << line.str() << "\n";
}

}  // namespace anisogran
