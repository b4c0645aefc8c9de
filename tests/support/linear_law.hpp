// The paper's law of a scene, for tests that check Eq. (contactmodel) by its parameters.
#pragma once

#include <gtest/gtest.h>

#include "scene/scene.hpp"

namespace anisogran::testing {

// The scene's normal law as a LinearSpringDashpot; fails the test (by throwing) otherwise.
inline const LinearSpringDashpot& linear_law(const Scene& scene) {
  return dynamic_cast<const LinearSpringDashpot&>(*scene.normal);
}

}  // namespace anisogran::testing
