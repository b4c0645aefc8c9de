#include "protocols/path_steps.hpp"

#include <cmath>
#include <sstream>

namespace anisogran {

std::int64_t bounded_path_steps(double duration, double time_step, const std::string& option,
                                double value, const std::string& goal) {
  const double steps = std::ceil(duration / time_step);
  if (!(steps <= kMaximumPathSteps)) {
    std::ostringstream message;
    message << option << " " << exact_number(value) << ": reaching " << goal << " would take "
            << steps << " time steps of " << time_step << " s, more than the " << kMaximumPathSteps
            << " a run may take; choose a larger " << option;
    throw UsageError(message.str());
  }
  return static_cast<std::int64_t>(steps);
}

}  // namespace anisogran
