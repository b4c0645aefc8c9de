// A DEM run: spheres (frictionless, or with the scene's tangential law) in a periodic box that
// deforms along a prescribed diagonal true strain rate (sections 2-3 of the paper), integrated with
// velocity Verlet in double precision, on OpenMP threads.
//
// VELOCITIES. The box deforms homogeneously: the affine (streaming) velocity field is
// u_a(x) = -rate_a x_a (compression positive, L_a = L_a(0) exp(-eps_a)). The velocity the
// engine stores, integrates and writes to a state is the PECULIAR velocity v = dx/dt - u(x),
// the motion relative to the deforming box. One step (velocity Verlet):
//   v_p = v + dt f/m;  v += (dt/2) f/m;  x = (x + dt v) o L(t+dt)/L(t)   (peculiar drift, then
//   the affine map);  f = f(x, v_p, rate);  v += (dt/2) f/m.
// Velocity-dependent forces (dashpot, background damping) see the predicted full-step
// velocity v_p rather than the half-step one: this makes them second order in dt (Heun), e.g.
// a free particle's decay under background damping and the restitution coefficient at the
// scene's step t_c/50 are exact to O(dt^2) instead of O(dt). Conservative forces are unaffected.
// A particle at rest in the box (v = 0) is carried exactly with the affine field. Forces see:
//   - the contact dashpot: the FULL relative velocity, v_i - v_j + u(x_i) - u(x_j), i.e.
//     v_i - v_j - rate o l, because the overlap rate d(delta)/dt is a physical rate;
//   - background damping: the peculiar velocity only (the medium streams with the box), so a
//     uniformly deforming packing feels no drag;
// Kinetic energy is likewise the peculiar kinetic energy.
// ROTATION. Only with a tangential law: angular velocities w (the affine field of a diagonal
// deformation has no vorticity, so w is absolute) are kicked with the torques like v with the
// forces (I = 2/5 m r^2, predicted w_p likewise), and the contact history lives per list pair
// (engine/contact_history.hpp). A frictionless scene has none of these arrays.
//
// THREADS. Results are bit-identical for any number of threads: each particle's force is
// summed over its pairs in a fixed order (engine/force_loop.hpp), the neighbour list does not
// depend on the partition, and every reduction runs in a fixed order.
//
// ORDER. Internally particles are kept in cell order (reordered at list builds); ids travel
// with them. state() and contacts() use the order of the input state.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/state.hpp"
#include "engine/force_loop.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particle_arrays.hpp"
#include "engine/saved_fields.hpp"
#include "engine/strain_path.hpp"
#include "measures/contact.hpp"
#include "scene/scene.hpp"

namespace anisogran {

struct SimulationOptions {
  // Verlet skin in mean radii <r> (speed only: the rebuild criterion keeps every contact; the
  // results change at round-off, summation order); absent: the pair layout's (skin()).
  std::optional<double> skin_in_mean_radii;
  // Reorder particles into cell order at every this many neighbour-list builds (0: never).
  int reorder_interval = 1;
  // Time step, s; absent: scene.time_step_fraction * t_c of the smallest pair (scene/scene.hpp).
  std::optional<double> time_step;
  // Blow-up detection, every check_interval steps: non-finite values; a relative overlap
  // delta / min(r_i, r_j) above relative_overlap_limit; without driving (box held, no gravity) a
  // total energy above (1 + max_energy_growth) times the lowest seen since the driving stopped.
  // The limit 1 is where the smaller sphere's centre reaches the other's surface. A stable dense
  // packing of linear springs comes far beyond one half: its largest relative overlap is static
  // (0.37-0.40 in relaxed nu = 0.812 states, N = 1000) and grows with N as the extreme of more
  // contacts (0.42-0.46 at N = 1000, 0.488 at N = 9261, 0.502 at N = 2000 over a shear), while
  // an unstable run grows exponentially and passes any limit within a few checks
  // (docs/hard_cases.md, HardShear.DenseShearBeyondHalfTheSmallerRadius).
  std::int64_t check_interval = 200;
  double relative_overlap_limit = 1.0;
  double max_energy_growth = 0.1;
  // Where the normal-force pass runs (engine/force_loop.hpp): the list, or the cluster layout
  // where it applies (speed only: the layouts differ in the order of the sums and in the
  // round-off of the overlaps; docs/engine.md "Cluster pairs").
  PairLayout pair_layout = PairLayout::list;

  // Measured in docs/engine.md ("Skin"), dense N = 9261 packing: on the list 0.15 is 12-35 %
  // faster than 0.3 (1-5 % for N <= 2000); the cluster layout's pair pass costs less per listed
  // pair, so it gains from rebuilding less: 0.4 is ~8 % faster than 0.15 there.
  static constexpr double kListSkin = 0.15, kClusterSkin = 0.4;
  double skin() const {
    return skin_in_mean_radii.value_or(pair_layout == PairLayout::cluster ? kClusterSkin
                                                                          : kListSkin);
  }
};

// The run's clock, its strain rate, the strain path with where it started, and the blow-up
// check's reference: the part of EngineState that the Simulation keeps as it is saved (its
// run_), so that engine_state() and restore() copy it whole.
struct RunState {
  Vec3 rate = Vec3::Zero();  // 1/s, the rate in effect now
  // The box at the step the path started from.
  Vec3 path_start_lengths = Vec3::Ones(), path_start_strain = Vec3::Zero();
  StrainPath path;
  double time_step = 0, time = 0;  // s
  // Time is time_base + (step - step_base) time_step, never summed step by step.
  double time_base = 0;
  std::int64_t step = 0, step_base = 0;
  std::int64_t path_start_step = 0, path_steps = 0;  // path_steps: the path's length in steps
  // The lowest total energy since the driving stopped (absent while driven).
  std::optional<double> lowest_undriven_energy;

  // Every member, once (engine/saved_fields.hpp).
  template <class Self, class Visit>
  static void visit_fields(Self& self, Visit&& visit) {
    visit("rate", self.rate);
    visit("path_start_lengths", self.path_start_lengths);
    visit("path_start_strain", self.path_start_strain);
    visit("path", self.path);
    visit("time_step", self.time_step);
    visit("time", self.time);
    visit("time_base", self.time_base);
    visit("step", self.step);
    visit("step_base", self.step_base);
    visit("path_start_step", self.path_start_step);
    visit("path_steps", self.path_steps);
    visit("lowest_undriven_energy", self.lowest_undriven_energy);
  }
};

// Everything that evolves during a run, exactly: a checkpoint (protocols/checkpoint_file.hpp)
// holds it, and a Simulation made from the same input, scene and options and given it by
// restore() continues bit for bit as the saved one would have. What comes from the input, the
// scene and the options (radii, masses, ids, the contact law, the skin) is not part of it,
// except for the internal order of the particles.
struct EngineState {
  std::vector<std::int32_t> input_index;          // N, the internal order
  std::vector<double> position, velocity, force;  // 3N, internal order
  // With a tangential law only: 3N, internal order; and the history, 3 per list pair.
  std::vector<double> angular_velocity, torque;
  std::vector<double> tangential_displacement;
  PeriodicBox box;
  RunState run;
  NeighborList::Saved list;

  // Whether the run has a tangential law (and so the members only such a run has).
  bool has_tangential_law() const { return !angular_velocity.empty(); }

  // Every member, once (engine/saved_fields.hpp), in the order of the checkpoint file: the box's
  // and the run's members beside the others, the neighbour list's in a group of its own.
  template <class Self, class Visit>
  static void visit_fields(Self& self, Visit&& visit) {
    visit("input_index", self.input_index);
    visit("position", self.position, {.three_per_particle = true});
    visit("velocity", self.velocity, {.three_per_particle = true});
    visit("force", self.force, {.three_per_particle = true});
    visit("angular_velocity", self.angular_velocity,
          {.three_per_particle = true, .tangential_only = true});
    visit("torque", self.torque, {.three_per_particle = true, .tangential_only = true});
    visit("tangential_displacement", self.tangential_displacement, {.tangential_only = true});
    visit("box_lengths", self.box.lengths);
    visit("box_strain", self.box.strain);
    RunState::visit_fields(self.run, visit);
    visit("neighbor_list", self.list);
  }
};

class Simulation {
 public:
  // Copies the state's particles and box (positions need not be wrapped). Throws Error on an
  // inconsistent state or a box too small for the interaction range.
  Simulation(const PackingState& state, const Scene& scene, const SimulationOptions& options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // --- Deformation -----------------------------------------------------------------------
  // The box follows `path` from the current step; after its end (or for an empty path) the box
  // is held. The last step of a path is shortened in strain so that the path's final strain is
  // met exactly.
  void set_strain_path(const StrainPath& path);
  std::int64_t path_steps_left() const;
  Vec3 strain_rate() const { return run_.rate; }  // 1/s, the rate in effect now

  // --- Time stepping ---------------------------------------------------------------------
  void advance(std::int64_t steps);
  void advance_path() { advance(path_steps_left()); }
  // Advances in chunks of check_every steps until stop(*this) is true or max_steps are done;
  // returns the number of steps taken.
  std::int64_t advance_until(const std::function<bool(const Simulation&)>& stop,
                             std::int64_t check_every, std::int64_t max_steps);
  // observer(*this) after every step whose number is a multiple of `every` (0: none).
  void set_observer(std::int64_t every, std::function<void(const Simulation&)> observer);

  double time_step() const { return run_.time_step; }  // s
  // t_c of the smallest pair (the scene's law), s: the time scale the step must resolve.
  double smallest_contact_duration() const;
  // Changes the step (FIRE does); not while a strain path is being followed.
  void set_time_step(double dt);
  std::int64_t step() const { return run_.step; }
  double time() const { return run_.time; }  // s
  const PeriodicBox& box() const { return box_; }
  std::size_t size() const { return particles_.size(); }
  const Scene& scene() const { return scene_; }
  const std::string& force_description() const { return force_loop_->description(); }
  std::int64_t neighbor_list_builds() const { return list_.builds(); }
  std::size_t neighbor_pairs() const { return list_.pair_count(); }

  // --- Checkpoints ----------------------------------------------------------------------
  EngineState engine_state() const;
  // Continues from a saved engine state of a run that started from the same input (the
  // particles are matched by their input index). Throws Error if it does not fit.
  void restore(const EngineState& saved);

  // --- Observables -----------------------------------------------------------------------
  // The run as a packing state: input order, ids, wrapped positions, peculiar velocities, box
  // lengths and strain, step, time, the input's scene text and provenance.
  PackingState state() const;
  // Touching pairs now (indices in input order, i < j, sorted), for lib/measures.
  ContactList contacts() const;
  // (1/2) sum m v^2 of the peculiar velocities (+ (1/2) I w^2 with a tangential law), J
  double kinetic_energy() const;
  double elastic_energy() const;        // sum of the laws' U over contacts (normal, tangential), J
  double max_unbalanced_force() const;  // max_i |f_i| of the total force, N
  double mean_contact_force() const;    // mean |f^n| over contacts, N (0 without contacts)
  Vec3 momentum() const;                // sum m v, kg m/s

  // --- Velocity control (FIRE, engine/relax.hpp) ---------------------------------------
  double power() const;  // sum_i f_i . v_i, W
  // v <- (1 - alpha) v + alpha |v| f / |f|, with the norms of the whole 3N vectors.
  void mix_velocities(double alpha);
  void zero_velocities();

 private:
  // What a step starts from: the box at its end and the first half of its velocity Verlet
  // step (engine/verlet.hpp) from the current state, on this simulation's arrays.
  struct StepStart {
    Vec3 lengths, strain, rate;
    FirstHalfStep first_half;
  };
  StepStart step_start(std::int64_t step);
  // One step; `another_follows` in this advance(), so that nothing reads the state in between.
  void step_once(bool another_follows);
  void rebuild(const ContactHistory* initial = nullptr);
  void compute_forces();
  ForceInput force_input() const;
  void check_blow_up();
  Vec3 lengths_at(std::int64_t step, Vec3& strain, Vec3& rate) const;
  std::string describe(std::size_t internal_index) const;

  Scene scene_;
  SimulationOptions options_;
  std::unique_ptr<ForceLoop> force_loop_;
  ParticleArrays particles_;
  NeighborList list_;
  PairArrays pairs_;
  PeriodicBox box_;
  RunState run_;
  std::int64_t observer_every_ = 0;
  std::function<void(const Simulation&)> observer_;
  std::string scene_yaml_;
  Provenance provenance_;
};

}  // namespace anisogran
