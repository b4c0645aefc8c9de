// The laws and effects the scene parser knows, by name, made from their lists
// (scene/laws/registry.hpp, scene/effects/registry.hpp): the registered ones, or in a test the
// registered ones and one more.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/effects/registry.hpp"
#include "scene/laws/registry.hpp"

namespace YAML {
class Node;
}

namespace anisogran {

class SceneReader;

struct SceneTable {
  // A law's or effect's YAML name and the function that reads its keys (its static parse).
  template <class Interface>
  struct Entry {
    const char* name;
    std::shared_ptr<const Interface> (*parse)(const SceneReader&, const YAML::Node&,
                                              const std::string&);
  };
  std::vector<Entry<NormalLaw>> normal;          // contact.normal.law
  std::vector<Entry<TangentialLaw>> tangential;  // contact.tangential.law
  std::vector<Entry<BodyEffect>> effects;        // top-level keys, in this order
};

template <class... Normal, class... Tangential, class... Effects>
SceneTable scene_table(LawList<Normal...>, LawList<Tangential...>, EffectList<Effects...>) {
  return {{{Normal::kName, &Normal::parse}...},
          {{Tangential::kName, &Tangential::parse}...},
          {{Effects::kName, &Effects::parse}...}};
}

// NormalLaws, TangentialLaws and BodyEffects.
const SceneTable& registered_parts();

}  // namespace anisogran
