#include "measures/contact.hpp"

#include <string>

namespace anisogran {

void throw_degenerate_branch(const Contact& contact, std::size_t index) {
  throw Error("contact " + std::to_string(index) + " (particles " + std::to_string(contact.i) +
              ", " + std::to_string(contact.j) + ") has branch length " +
              std::to_string(contact.branch.norm()) + " m; expected a finite, positive length");
}

void throw_bad_particles(const Contact& contact, std::size_t index, std::size_t particle_count) {
  throw Error("contact " + std::to_string(index) + " joins particles " + std::to_string(contact.i) +
              " and " + std::to_string(contact.j) + "; expected two different indices in [0, " +
              std::to_string(particle_count) + ")");
}

}  // namespace anisogran
