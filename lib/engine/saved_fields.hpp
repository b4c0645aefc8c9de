// The saved state of a run (EngineState in engine/simulation.hpp, with its RunState and the
// neighbour list's Saved) lists each of its members once, in
//   template <class Self, class Visit> static void visit_fields(Self& self, Visit&& visit)
// which calls visit(name, member, traits) for every member (Self: the struct or the const
// struct), in the order of the checkpoint file and under the file's names (docs/format.md
// "Checkpoints"). The checkpoint file is written and read through it, by the member's type
// (protocols/checkpoint_file.cpp), and the tests fill, compare and count the members through it,
// so that a member listed there is saved, read back and checked, and a member not listed there
// fails a test (tests/lib/protocols/test_checkpoint_file.cpp).
#pragma once

namespace anisogran {

// What the checkpoint file needs to know of a member besides its name and type.
struct FieldTraits {
  // Three values per particle: a reader checks the length against the particle count.
  bool three_per_particle = false;
  // An array only a tangential law has: empty, and absent from the file, in a frictionless run.
  bool tangential_only = false;
};

}  // namespace anisogran
