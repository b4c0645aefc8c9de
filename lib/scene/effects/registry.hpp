// The body effects a scene can list, one list that the scene parser (scene/scene.cpp), the force
// loop (engine/force_passes.hpp) and the tests read. A new effect is its files in scene/effects/
// and one entry here (docs/engine.md, "Adding an effect").
#pragma once

#include "scene/effects/background_damping.hpp"
#include "scene/effects/gravity.hpp"

namespace anisogran {

template <class... Effects>
struct EffectList {};

using BodyEffects = EffectList<BackgroundDamping, Gravity>;

// A list with one effect more (a test's effect beside the registered ones).
template <class List, class Effect>
struct WithEffectOf;
template <class... Effects, class Effect>
struct WithEffectOf<EffectList<Effects...>, Effect> {
  using type = EffectList<Effects..., Effect>;
};
template <class List, class Effect>
using WithEffect = typename WithEffectOf<List, Effect>::type;

}  // namespace anisogran
