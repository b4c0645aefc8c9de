// The contact laws a scene can name, one list per kind. The scene parser (scene/scene.cpp), the
// force loop (engine/force_loop.cpp) and the tests typed over the laws (tests/lib/engine/
// test_law_contract.cpp) all read these lists; each law carries its own name (kName), keys
// (parse), an example of them (kExample: the contract tests' instance) and its LAMMPS form
// (lammps_model). A new law is its files in scene/laws/ and
// one entry here (docs/contact_laws.md, "Adding a law").
#pragma once

#include "core/type_list.hpp"
#include "scene/laws/hertz_tsuji.hpp"
#include "scene/laws/linear_spring_dashpot.hpp"
#include "scene/laws/linear_spring_dashpot_coulomb.hpp"

namespace anisogran {

template <class... Laws>
using LawList = TypeList<Laws...>;

using NormalLaws = LawList<LinearSpringDashpot, HertzTsuji>;
using TangentialLaws = LawList<LinearSpringDashpotCoulomb>;

}  // namespace anisogran
