#include "engine/force_loop.hpp"

#include "engine/force_passes.hpp"

namespace anisogran {

std::unique_ptr<ForceLoop> make_force_loop(const Scene& scene, PairLayout layout) {
  return force_passes::make_force_loop_of<NormalLaws, TangentialLaws>(scene, layout);
}

}  // namespace anisogran
