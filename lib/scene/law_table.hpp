// The laws the scene parser knows, by name, made from law lists (scene/laws/registry.hpp): the
// registered ones, or in a test the registered ones and one more.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/laws/registry.hpp"

namespace YAML {
class Node;
}

namespace anisogran {

class SceneReader;

struct LawTable {
  // A law's YAML name and the function that reads its keys (its static parse).
  template <class Interface>
  struct Entry {
    const char* name;
    std::shared_ptr<const Interface> (*parse)(const SceneReader&, const YAML::Node&,
                                              const std::string&);
  };
  std::vector<Entry<NormalLaw>> normal;          // contact.normal.law
  std::vector<Entry<TangentialLaw>> tangential;  // contact.tangential.law
};

template <class... Normal, class... Tangential>
LawTable law_table(LawList<Normal...>, LawList<Tangential...>) {
  return {{{Normal::kName, &Normal::parse}...}, {{Tangential::kName, &Tangential::parse}...}};
}

// NormalLaws and TangentialLaws.
const LawTable& registered_laws();

}  // namespace anisogran
