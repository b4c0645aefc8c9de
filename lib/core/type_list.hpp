// A compile-time list of classes, and the same list with one more (the registries of contact
// laws and body effects, scene/laws/registry.hpp and scene/effects/registry.hpp, are such lists;
// a test adds its own law or effect with WithType).
#pragma once

namespace anisogran {

template <class... Types>
struct TypeList {};

template <class List, class Type>
struct WithTypeOf;
template <class... Types, class Type>
struct WithTypeOf<TypeList<Types...>, Type> {
  using type = TypeList<Types..., Type>;
};
template <class List, class Type>
using WithType = typename WithTypeOf<List, Type>::type;

}  // namespace anisogran
