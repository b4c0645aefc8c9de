// Visitors of the saved state's members (engine/saved_fields.hpp) for the tests: the size of the
// members a struct visits, every member's values by name, and an engine state whose every member
// holds values of its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/simulation.hpp"

namespace anisogran::testing {

template <class T>
constexpr bool kUnknownMember = false;

// The sum of sizeof over the members T::visit_fields visits (a nested struct counts whole).
template <class T>
std::size_t visited_bytes() {
  T probe;
  std::size_t bytes = 0;
  T::visit_fields(probe, [&]<class Member>(const char*, const Member&, FieldTraits = {}) {
    bytes += sizeof(Member);
  });
  return bytes;
}

// Every member's values as doubles, by name ("neighbor_list/<name>" for the list's), in the
// visiting order: an unset optional has none, the strain path 4 per segment.
using MemberValues = std::vector<std::pair<std::string, std::vector<double>>>;

class Flatten {
 public:
  Flatten(MemberValues& out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}

  template <class T>
  void operator()(const char* name, const T& member, FieldTraits = {}) const {
    const std::string key = prefix_ + name;
    std::vector<double> values;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::int64_t>) {
      values = {static_cast<double>(member)};
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (member) values = {*member};
    } else if constexpr (std::is_same_v<T, Vec3>) {
      values = {member[0], member[1], member[2]};
    } else if constexpr (std::is_same_v<T, std::vector<double>> ||
                         std::is_same_v<T, std::vector<std::int32_t>> ||
                         std::is_same_v<T, std::vector<std::uint8_t>>) {
      values.assign(member.begin(), member.end());
    } else if constexpr (std::is_same_v<T, StrainPath>) {
      for (const StrainSegment& segment : member.segments())
        values.insert(values.end(),
                      {segment.rate[0], segment.rate[1], segment.rate[2], segment.duration});
    } else if constexpr (std::is_same_v<T, NeighborList::Saved>) {
      NeighborList::Saved::visit_fields(member, Flatten(out_, key + "/"));
      return;
    } else {
      static_assert(kUnknownMember<T>, "a member type these tests do not know");
    }
    out_.emplace_back(key, std::move(values));
  }

 private:
  MemberValues& out_;
  std::string prefix_;
};

inline MemberValues member_values(const EngineState& state) {
  MemberValues out;
  EngineState::visit_fields(state, Flatten(out, ""));
  return out;
}

// Gives each member it visits values that no other member has and that no default is: the k-th
// value drawn is k + 0.5 (k for indices and counters, which stay below 256 for the list's image
// codes). Arrays get kParticles values (the particle count, by input_index), or three per
// particle where the traits say so; the strain path two segments.
class Fill {
 public:
  static constexpr std::size_t kParticles = 2;

  template <class T>
  void operator()(const char*, T& member, FieldTraits traits = {}) {
    const std::size_t length = traits.three_per_particle ? 3 * kParticles : kParticles;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
      member = number();
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      member = ++drawn_;
    } else if constexpr (std::is_same_v<T, Vec3>) {
      member = vector();
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      for (std::size_t k = 0; k < length; ++k) member.push_back(number());
    } else if constexpr (std::is_same_v<T, std::vector<std::int32_t>> ||
                         std::is_same_v<T, std::vector<std::uint8_t>>) {
      for (std::size_t k = 0; k < length; ++k)
        member.push_back(static_cast<typename T::value_type>(++drawn_));
    } else if constexpr (std::is_same_v<T, StrainPath>) {
      for (int segment = 0; segment < 2; ++segment) member.then(vector(), number());
    } else if constexpr (std::is_same_v<T, NeighborList::Saved>) {
      NeighborList::Saved::visit_fields(member, *this);
    } else {
      static_assert(kUnknownMember<T>, "a member type these tests do not know");
    }
  }

 private:
  double number() { return static_cast<double>(++drawn_) + 0.5; }
  Vec3 vector() { return {number(), number(), number()}; }  // a braced list: in this order
  std::int64_t drawn_ = 0;
};

inline EngineState filled_engine_state() {
  EngineState state;
  EngineState::visit_fields(state, Fill());
  return state;
}

}  // namespace anisogran::testing
