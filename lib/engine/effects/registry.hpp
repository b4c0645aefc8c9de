// The optional body effects a scene can list, in one list that the force loop reads
// (engine/force_passes.hpp); a scene picks any subset, each subset compiled once.
#pragma once

#include "engine/effects/background_damping.hpp"
#include "engine/effects/gravity.hpp"

namespace anisogran {

template <class... Effects>
struct EffectList {};

using BodyEffects = EffectList<effects::BackgroundDamping, effects::Gravity>;

}  // namespace anisogran
