// The force loop of a scene: assembled once, at start-up, from exactly the contact law and the
// effects the scene lists (lib/scene/scene.hpp). Two passes, each a separately compiled template
// instantiation: the pair pass for the scene's normal law, the body pass for its subset of body
// effects, so choosing a law and choosing effects add instantiations, never multiply them. A
// disabled effect is neither a branch in the inner loop nor memory.
//
// Pair pass: one per normal law (scene/laws/: linear_spring_dashpot, Eq. (contactmodel);
//   hertz_tsuji),
//   listed in NormalLaws of scene/laws/registry.hpp; the law is a final class, so its force is
//   inlined. The passes are templates in engine/force_passes.hpp.
// Body effects, one class per effect under scene/effects/ (after LAMMPS' one-fix-per-file
// registration): background_damping (f_b = -gamma_b v), gravity (m g). Each is a final
// BodyEffect with its key (kName, parse), an inline add_force(mass, velocity, force), its spin
// drag and its LAMMPS commands; adding one means writing its files and naming it in BodyEffects
// of scene/effects/registry.hpp (as MercuryDPM composes Species<NormalSpecies, ...> from
// independent parts; docs/engine.md "Adding an effect"). docs/contact_laws.md says how a
// normal or tangential law plugs in.
// Tangential pass: only for a scene with a tangential law, one per law (TangentialLaws of
// scene/laws/registry.hpp), between the two: it adds the tangential forces to the pair forces and
// sets the torques. A frictionless scene has none, and its pair and body passes are unchanged.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/cluster_pairs.hpp"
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
  // With a tangential law only. The contacts' history, 3 per list pair, for contacts() (compute()
  // uses PairArrays'); and the step over which compute() advances it: 0 evaluates the forces of
  // the stored history without changing it (a force evaluation outside a time step), dt > 0 adds
  // the slip of this step (engine/simulation.cpp).
  const std::vector<double>* tangential_displacement = nullptr;
  double history_time_step = 0;
  // > 0: as soon as a particle's force is complete, compute() also kicks its velocity,
  // particles.velocity += kick_time_step f / m (velocity Verlet's second half kick, in the last
  // pass instead of a pass of its own: the same sums); compute()'s `velocity` must then be
  // another array (the predicted velocities). 0: the velocities are left alone.
  double kick_time_step = 0;
  // With kick_time_step > 0: the next step's first half (engine/verlet.hpp), which compute() may
  // run in the same last pass, a chunk of particles right after their kick (one pass over the
  // particles where there were two, the same numbers). The cluster layout does, and says so in
  // ClusterScratch::next_first_half_done; the list layout leaves it to the integrator.
  const FirstHalfStep* next_first_half = nullptr;
};

// Per-pair arrays of the force loop, in the list's pair order, owned by the engine.
struct PairArrays {
  std::vector<double> force;  // 3 per pair: scratch, the pair's force on its particle i
  // With a tangential law only (empty otherwise): the contact history, the tangential spring's
  // stretch xi of i's contact point relative to the partner's, m (zero: not touching); and
  // scratch n x f_t, from which the torques on both particles follow.
  std::vector<double> tangential_displacement;
  std::vector<double> torque_arm;
  // Frictionless scenes on the cluster layout only (engine/cluster_pairs.hpp): its scratch.
  ClusterScratch cluster;
};

// Where pass 1 runs: PairLayout::list on the list; PairLayout::cluster on the cluster layout
// where it applies (a frictionless scene, a law with a lane form, a processor with AVX-512:
// docs/engine.md "Cluster pairs"), on the list otherwise.
enum class PairLayout { list, cluster };

class ForceLoop {
 public:
  virtual ~ForceLoop() = default;
  // particles.force = sum of every listed effect at the current positions and the (peculiar)
  // velocities `velocity` (3N: particles.velocity or particles.predicted_velocity); with a
  // tangential law also particles.torque, and the history advanced by input.history_time_step.
  // Each particle's force is summed in a fixed order, so the result is bit-identical on any
  // number of threads.
  virtual void compute(const ForceInput& input, const std::vector<double>& velocity,
                       ParticleArrays& particles, PairArrays& pairs) const = 0;
  // Touching pairs of the list (overlap > 0), internal indices: branch l = x_i - x_j
  // through the stored image, overlap, and the contact law's normal force; with a tangential
  // law the tangential force and spring energy of the stored history (input's).
  virtual ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const = 0;
  // max over the touching pairs of the list of relative_overlap (measures/packing.hpp; 0 with
  // none), the overlap as contacts() gives it; in parallel, without building the list.
  virtual double largest_relative_overlap(const ForceInput& input,
                                          const ParticleArrays& particles) const = 0;
  // Whether the scene has a tangential law: the engine then integrates angular velocities and
  // keeps PairArrays' history.
  virtual bool frictional() const = 0;
  // Whether pass 1 runs on the cluster layout (PairLayout; docs/engine.md "Cluster pairs").
  virtual bool clustered() const = 0;
  // "linear_spring_dashpot + linear_spring_dashpot_coulomb + background_damping", for logs.
  virtual const std::string& description() const = 0;
};

// The instantiation for exactly the scene's effects.
std::unique_ptr<ForceLoop> make_force_loop(const Scene& scene,
                                           PairLayout layout = PairLayout::list);

}  // namespace anisogran
