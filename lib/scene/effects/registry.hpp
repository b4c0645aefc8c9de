// The body effects a scene can list, one list that the scene parser (scene/scene.cpp), the force
// loop (engine/force_passes.hpp) and the tests read. A new effect is its files in scene/effects/
// and one entry here (docs/engine.md, "Adding an effect").
#pragma once

#include "core/type_list.hpp"
#include "scene/effects/background_damping.hpp"
#include "scene/effects/gravity.hpp"

namespace anisogran {

template <class... Effects>
using EffectList = TypeList<Effects...>;

using BodyEffects = EffectList<BackgroundDamping, Gravity>;

}  // namespace anisogran
