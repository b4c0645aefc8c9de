// What the tests typed over a registry (test_law_contract.cpp, test_effect_contract.cpp) share:
// a list's classes as GoogleTest types, and one force evaluation of a state with the force loop
// made from given lists.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>

#include "core/type_list.hpp"
#include "engine/force_passes.hpp"

namespace anisogran::testing {

template <class List>
struct GTestTypesOf;
template <class... Types>
struct GTestTypesOf<TypeList<Types...>> {
  using type = ::testing::Types<Types...>;
};

struct ForcesOfAState {
  ParticleArrays particles;  // input order (never reordered), forces set
  std::size_t contacts = 0;  // touching pairs
};

// The forces of `state` (velocities as given) by the force loop of the lists, evaluated once.
template <class Normal, class Tangential, class Effects>
ForcesOfAState forces_of(const Scene& scene, const PackingState& state) {
  ForcesOfAState out{ParticleArrays::from(state.particles)};
  NeighborList list(0.15e-3);
  list.build(out.particles, state.box.lengths, /*reorder=*/false);
  const auto loop = force_passes::make_force_loop_of<Normal, Tangential, Effects>(scene);
  const ForceInput input{list, NeighborList::image_shifts(state.box.lengths), Vec3::Zero()};
  PairArrays pairs;
  pairs.force.assign(3 * list.partner().size(), 0.0);
  loop->compute(input, out.particles.velocity, out.particles, pairs);
  out.contacts = loop->contacts(input, out.particles).size();
  return out;
}

}  // namespace anisogran::testing
