// The force loop of a scene: assembled once, at start-up, from exactly the contact law and the
// effects the scene lists (lib/scene/scene.hpp). Two passes, each a separately compiled template
// instantiation: the pair pass for the scene's normal law, the body pass for its subset of body
// effects, so choosing a law and choosing effects add instantiations, never multiply them. A
// disabled effect is neither a branch in the inner loop nor memory.
//
// Pair pass: one per normal law (scene/laws/: linear_spring_dashpot, Eq. (contactmodel); hertz),
//   listed in NormalLaws of force_loop.cpp; the law is a final class, so its force is inlined.
// Body effects, one per file under engine/effects/ (after LAMMPS' one-style-per-file
// registration):
//   background_damping.hpp     f_b = -gamma_b v (scene.background_damping)
//   gravity.hpp                m g              (scene.gravity)
// A body effect is a struct with `name`, `static bool listed(const Scene&)`, a constructor from
// the Scene and `add_force(mass, velocity, force)`; adding one means writing its file and
// naming it in the BodyEffects list of force_loop.cpp (as MercuryDPM composes
// Species<NormalSpecies, ...> from independent parts). docs/contact_laws.md says how a law, and
// later a tangential law with per-contact history, plugs in.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/neighbor_list.hpp"
#include "engine/particle_arrays.hpp"
#include "measures/contact.hpp"
#include "scene/scene.hpp"

namespace anisogran {

// What a force evaluation reads besides the particles.
struct ForceInput {
  const NeighborList& list;
  std::array<double, 81> image_shift;  // NeighborList::image_shifts(current lengths)
  Vec3 strain_rate;  // current true strain rate, 1/s: affine velocity u_a(x) = -rate_a x_a
};

class ForceLoop {
 public:
  virtual ~ForceLoop() = default;
  // particles.force = sum of every listed effect at the current positions and the (peculiar)
  // velocities `velocity` (3N: particles.velocity or particles.predicted_velocity). pair_force
  // is scratch (3 per list pair). Each particle's force is summed in a fixed order, so the
  // result is bit-identical on any number of threads.
  virtual void compute(const ForceInput& input, const std::vector<double>& velocity,
                       ParticleArrays& particles, std::vector<double>& pair_force) const = 0;
  // Touching pairs of the list (overlap > 0), internal indices: branch l = x_i - x_j
  // through the stored image, overlap, and the contact law's normal force.
  virtual ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const = 0;
  // "linear_spring_dashpot + background_damping", for logs.
  virtual const std::string& description() const = 0;
};

// The instantiation for exactly the scene's effects.
std::unique_ptr<ForceLoop> make_force_loop(const Scene& scene);

}  // namespace anisogran
