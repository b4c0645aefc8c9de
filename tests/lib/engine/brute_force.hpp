// Reference contact search for the engine tests: every pair, nearest periodic image.
#pragma once

#include <map>
#include <utility>

#include "core/state.hpp"

namespace anisogran::testing {

// (i, j), i < j, of every touching pair -> overlap, m.
inline std::map<std::pair<int, int>, double> brute_force_overlaps(const PackingState& state) {
  std::map<std::pair<int, int>, double> out;
  const auto& p = state.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double overlap =
          p.radius[i] + p.radius[j] - state.box.minimum_image(p.position[i] - p.position[j]).norm();
      if (overlap > 0) out[{static_cast<int>(i), static_cast<int>(j)}] = overlap;
    }
  return out;
}

}  // namespace anisogran::testing
