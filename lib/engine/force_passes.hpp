// The force loop's passes as templates over the contact laws and body effects (the design:
// engine/force_loop.hpp). engine/force_loop.cpp instantiates them once for the registered lists;
// a test that adds a law or an effect instantiates them for its own list (make_force_loop_of).
// Include it only there: every pass is compiled where it is included.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <tuple>

#include "engine/cluster_kernel.hpp"
#include "engine/force_loop.hpp"
#include "engine/parallel.hpp"
#include "measures/packing.hpp"
#include "scene/effects/registry.hpp"
#include "scene/laws/registry.hpp"

namespace anisogran::force_passes {

// sum = the per-pair vectors (3 per pair) of the pairs naming j as partner, in increasing pair
// order (a fixed order: bit-identical on any number of threads).
inline void sum_over_partner_pairs(const std::int32_t* __restrict partner_first,
                                   const std::int32_t* __restrict partner_pairs, std::size_t j,
                                   const double* __restrict per_pair, double sum[3]) {
  sum[0] = sum[1] = sum[2] = 0.0;
  for (std::int32_t k = partner_first[j]; k < partner_first[j + 1]; ++k) {
    const std::size_t p = static_cast<std::size_t>(partner_pairs[k]);
    for (int a = 0; a < 3; ++a) sum[a] += per_pair[3 * p + a];
  }
}

// One list pair (i, j): separation l = x_i - x_j - shift through the stored image, and if the
// spheres overlap the contact law's normal force. Shared by the force pass and the contact
// query, so the law is evaluated in one place.
template <class Law>
struct PairKernel {
  struct Result {
    double branch[3];
    double overlap;
    double normal_force;  // on i along n = l / |l|
    double unit_scale;    // normal_force / |l|: force vector = unit_scale * l
  };

  // Returns false (and leaves result unset) when the spheres do not touch. Law is a final
  // class, so law.force is a direct, inlined call; the masses are loaded only if it uses them.
  static bool evaluate(const Law& law, const double* __restrict x, const double* __restrict v,
                       const double* __restrict radius, const double* __restrict mass,
                       std::size_t i, std::size_t j, const double* __restrict shift,
                       const double rate[3], Result& result) {
    const double lx = x[3 * i] - x[3 * j] - shift[0];
    const double ly = x[3 * i + 1] - x[3 * j + 1] - shift[1];
    const double lz = x[3 * i + 2] - x[3 * j + 2] - shift[2];
    const double contact_distance = radius[i] + radius[j];
    const double distance2 = lx * lx + ly * ly + lz * lz;
    if (distance2 >= contact_distance * contact_distance) return false;  // before any sqrt
    const double distance = std::sqrt(distance2);
    const double inverse_distance = 1.0 / distance;
    // Relative velocity of i with respect to j: peculiar part plus the affine streaming of the
    // box, u(x_i) - u(x_j) = -rate o l (the same for every periodic image).
    const double gx = v[3 * i] - v[3 * j] - rate[0] * lx;
    const double gy = v[3 * i + 1] - v[3 * j + 1] - rate[1] * ly;
    const double gz = v[3 * i + 2] - v[3 * j + 2] - rate[2] * lz;
    const double overlap_rate = -(gx * lx + gy * ly + gz * lz) * inverse_distance;
    result.branch[0] = lx;
    result.branch[1] = ly;
    result.branch[2] = lz;
    result.overlap = contact_distance - distance;
    result.normal_force = law.force(result.overlap, overlap_rate,
                                    ContactPair{radius[i], radius[j], mass[i], mass[j]});
    result.unit_scale = result.normal_force * inverse_distance;
    return true;
  }
};

// Pass 1: the force of each pair, on its first particle i, summed in list order; the pair's
// force is kept for its partner.
class PairPass {
 public:
  virtual ~PairPass() = default;
  virtual void compute(const ForceInput& input, const std::vector<double>& velocity,
                       ParticleArrays& particles, std::vector<double>& pair_force) const = 0;
  virtual ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const = 0;
  virtual const char* name() const = 0;
};

// The tangential part of one touching list pair (i, j) of branch l, distance |l| and normal
// force f^n: the relative velocity of the contact points (the full one, with the box's
// streaming, -rate o l, and the rotations: v_i - v_j - rate o l - (r_i w_i + r_j w_j) x n), its
// tangential part, and the spring stretch carried onto the current tangent plane.
struct TangentialKinematics {
  double normal[3];
  double slip_velocity[3];  // tangential relative velocity of i's contact point, m/s

  TangentialKinematics(const double* __restrict v, const double* __restrict w,
                       const double* __restrict radius, std::size_t i, std::size_t j,
                       const double l[3], double distance, const double rate[3]) {
    const double inverse = 1.0 / distance;
    for (int a = 0; a < 3; ++a) normal[a] = l[a] * inverse;
    tangential_velocity(v, w, radius, i, j, l, rate, slip_velocity);
  }

  void tangential_velocity(const double* __restrict v, const double* __restrict w,
                           const double* __restrict radius, std::size_t i, std::size_t j,
                           const double l[3], const double rate[3], double out[3]) const {
    const double* n = normal;
    double arm[3];  // r_i w_i + r_j w_j
    for (int a = 0; a < 3; ++a) arm[a] = radius[i] * w[3 * i + a] + radius[j] * w[3 * j + a];
    const double spin[3] = {arm[1] * n[2] - arm[2] * n[1], arm[2] * n[0] - arm[0] * n[2],
                            arm[0] * n[1] - arm[1] * n[0]};
    double g[3];
    for (int a = 0; a < 3; ++a) g[a] = v[3 * i + a] - v[3 * j + a] - rate[a] * l[a] - spin[a];
    const double along = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    for (int a = 0; a < 3; ++a) out[a] = g[a] - along * n[a];
  }

  // The stored stretch carried onto the tangent plane normal to n, its length kept (the
  // contact frame turns with the pair; LAMMPS' linear_history does the same).
  void onto_tangent_plane(const double* stored, double stretch[3]) const {
    const double along = stored[0] * normal[0] + stored[1] * normal[1] + stored[2] * normal[2];
    for (int a = 0; a < 3; ++a) stretch[a] = stored[a];
    if (along == 0.0) return;
    const double length2 = stored[0] * stored[0] + stored[1] * stored[1] + stored[2] * stored[2];
    for (int a = 0; a < 3; ++a) stretch[a] -= along * normal[a];
    const double projected2 =
        stretch[0] * stretch[0] + stretch[1] * stretch[1] + stretch[2] * stretch[2];
    const double scale = projected2 > 0.0 ? std::sqrt(length2 / projected2) : 0.0;
    for (int a = 0; a < 3; ++a) stretch[a] *= scale;
  }
};

// The branch l = x_i - x_j - shift of a list pair, and whether the spheres touch (the pair
// pass's own test, so both passes agree on every contact).
inline bool touching_branch(const double* __restrict x, const double* __restrict radius,
                            std::size_t i, std::size_t j, const double* __restrict shift,
                            double l[3], double& distance) {
  for (int a = 0; a < 3; ++a) l[a] = x[3 * i + a] - x[3 * j + a] - shift[a];
  const double contact_distance = radius[i] + radius[j];
  const double distance2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
  if (distance2 >= contact_distance * contact_distance) return false;
  distance = std::sqrt(distance2);
  return true;
}

// Pass 1b: the tangential force of each touching pair from its history, added to the pair's
// force (so that pass 2 gives the partner its reaction) and to particle i; the torques.
class TangentialPass {
 public:
  virtual ~TangentialPass() = default;
  virtual void compute(const ForceInput& input, const std::vector<double>& velocity,
                       ParticleArrays& particles, PairArrays& pairs) const = 0;
  // Sets the tangential force and energy of `contacts`, the touching pairs of the list in list
  // order (PairPass::contacts), from input's stored history.
  virtual void add_to(ContactList& contacts, const ForceInput& input,
                      const ParticleArrays& particles) const = 0;
  virtual const char* name() const = 0;
};

template <class Law>
class TangentialPassOf final : public TangentialPass {
 public:
  // spin_drag, kg/s: the listed effects' drag on the spins, torque -spin_drag r^2 w
  // (Scene::spin_drag; background damping's is (2/5) gamma_b), added in the torque sum below.
  TangentialPassOf(const Law& law, double spin_drag) : law_(law), spin_damping_(spin_drag) {}

  // Within a time step (history_time_step = dt) the forces see the predicted velocities, as the
  // normal dashpot does, and the stretch grows by the slip of the step, dt times the
  // tangential relative velocity at the step's middle (the half-kicked velocities, those of the
  // drift). Outside a step the stored stretch is only evaluated.
  void compute(const ForceInput& input, const std::vector<double>& velocity,
               ParticleArrays& particles, PairArrays& pairs) const override {
    const NeighborList& list = input.list;
    const std::int64_t n = static_cast<std::int64_t>(particles.size());
    const double dt = input.history_time_step;
    const bool advance = dt > 0.0;
    if (pairs.tangential_displacement.size() != 3 * list.pair_count())
      throw Error("force loop: the contact history has " +
                  std::to_string(pairs.tangential_displacement.size() / 3) + " pairs, the list " +
                  std::to_string(list.pair_count()));
    pairs.torque_arm.resize(3 * list.pair_count());
    const double* __restrict x = particles.position.data();
    const double* __restrict v = velocity.data();
    const double* __restrict w =
        advance ? particles.predicted_angular_velocity.data() : particles.angular_velocity.data();
    const double* __restrict v_half = particles.velocity.data();
    const double* __restrict w_half = particles.angular_velocity.data();
    const double* __restrict radius = particles.radius.data();
    double* __restrict f = particles.force.data();
    double* __restrict torque = particles.torque.data();
    double* __restrict fp = pairs.force.data();
    double* __restrict history = pairs.tangential_displacement.data();
    double* __restrict arm = pairs.torque_arm.data();
    const std::int32_t* __restrict first = list.first().data();
    const std::int32_t* __restrict partner = list.partner().data();
    const std::uint8_t* __restrict image = list.image().data();
    const double* shift = input.image_shift.data();
    const double rate[3] = {input.strain_rate[0], input.strain_rate[1], input.strain_rate[2]};
    const Law law = law_;

    // Captured by value, as in the pair pass: the pointers stay in registers.
    for_each_particle(n, [=](std::size_t i) {
      double fi[3] = {0.0, 0.0, 0.0}, ti[3] = {0.0, 0.0, 0.0};
      for (std::int32_t k = first[i]; k < first[i + 1]; ++k) {
        const std::size_t p = static_cast<std::size_t>(k);
        const std::size_t j = static_cast<std::size_t>(partner[p]);
        double l[3], distance;
        if (!touching_branch(x, radius, i, j, shift + 3 * image[p], l, distance)) {
          for (int a = 0; a < 3; ++a) history[3 * p + a] = arm[3 * p + a] = 0.0;  // contact lost
          continue;
        }
        const TangentialKinematics contact(v, w, radius, i, j, l, distance, rate);
        const double* nn = contact.normal;
        const double normal_force =
            fp[3 * p] * nn[0] + fp[3 * p + 1] * nn[1] + fp[3 * p + 2] * nn[2];
        double stretch[3], ft[3];
        contact.onto_tangent_plane(history + 3 * p, stretch);
        if (advance) {
          double slip[3];
          contact.tangential_velocity(v_half, w_half, radius, i, j, l, rate, slip);
          for (int a = 0; a < 3; ++a) stretch[a] += dt * slip[a];
        }
        law.force(stretch, contact.slip_velocity, normal_force, ft);
        if (advance)
          for (int a = 0; a < 3; ++a) history[3 * p + a] = stretch[a];
        const double c[3] = {nn[1] * ft[2] - nn[2] * ft[1], nn[2] * ft[0] - nn[0] * ft[2],
                             nn[0] * ft[1] - nn[1] * ft[0]};
        for (int a = 0; a < 3; ++a) {
          fp[3 * p + a] += ft[a];
          fi[a] += ft[a];
          arm[3 * p + a] = c[a];
          ti[a] -= radius[i] * c[a];  // (-r_i n) x f_t
        }
      }
      for (int a = 0; a < 3; ++a) {
        f[3 * i + a] += fi[a];
        torque[3 * i + a] = ti[a];
      }
    });
    // The partners' torques, (r_j n) x (-f_t) = -r_j n x f_t: not the opposite of i's unless the
    // radii are equal, so summed from the stored n x f_t in increasing pair order.
    const std::int32_t* __restrict partner_first = list.partner_first().data();
    const std::int32_t* __restrict partner_pairs = list.partner_pairs().data();
    const double spin_damping_rate = spin_damping_;
    for_each_particle(n, [=](std::size_t j) {
      double sum[3];
      sum_over_partner_pairs(partner_first, partner_pairs, j, arm, sum);
      const double spin_damping = spin_damping_rate * radius[j] * radius[j];
      for (int a = 0; a < 3; ++a)
        torque[3 * j + a] -= radius[j] * sum[a] + spin_damping * w[3 * j + a];
    });
  }

  void add_to(ContactList& contacts, const ForceInput& input,
              const ParticleArrays& particles) const override {
    if (!input.tangential_displacement ||
        input.tangential_displacement->size() != 3 * input.list.pair_count())
      throw Error("contacts: the scene's tangential law needs the contact history of the list");
    const NeighborList& list = input.list;
    const double rate[3] = {input.strain_rate[0], input.strain_rate[1], input.strain_rate[2]};
    const double* history = input.tangential_displacement->data();
    std::size_t c = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
      for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k) {
        const std::size_t p = static_cast<std::size_t>(k);
        const std::size_t j = static_cast<std::size_t>(list.partner()[p]);
        double l[3], distance;
        if (!touching_branch(particles.position.data(), particles.radius.data(), i, j,
                             input.image_shift.data() + 3 * list.image()[p], l, distance))
          continue;
        Contact& contact = contacts.at(c++);
        const TangentialKinematics kinematics(particles.velocity.data(),
                                              particles.angular_velocity.data(),
                                              particles.radius.data(), i, j, l, distance, rate);
        double stretch[3], ft[3];
        kinematics.onto_tangent_plane(history + 3 * p, stretch);
        law_.force(stretch, kinematics.slip_velocity, contact.normal_force, ft);
        contact.tangential_force = Vec3(ft[0], ft[1], ft[2]);
        contact.tangential_energy = law_.elastic_energy(
            stretch[0] * stretch[0] + stretch[1] * stretch[1] + stretch[2] * stretch[2]);
      }
    if (c != contacts.size())
      throw Error("contacts: the tangential pass found " + std::to_string(c) + " contacts, the " +
                  "normal pass " + std::to_string(contacts.size()));
  }

  const char* name() const override { return law_.name(); }

 private:
  Law law_;
  double spin_damping_;  // the effects' spin drag, kg/s
};

template <class Law>
class PairPassOf final : public PairPass {
 public:
  explicit PairPassOf(const Law& law) : law_(law) {}

  void compute(const ForceInput& input, const std::vector<double>& velocity,
               ParticleArrays& particles, std::vector<double>& pair_force) const override {
    const NeighborList& list = input.list;
    const std::int64_t n = static_cast<std::int64_t>(particles.size());
    pair_force.resize(3 * list.pair_count());
    const double* __restrict x = particles.position.data();
    const double* __restrict v = velocity.data();
    const double* __restrict radius = particles.radius.data();
    const double* __restrict mass = particles.mass.data();
    double* __restrict f = particles.force.data();
    double* __restrict fp = pair_force.data();
    const std::int32_t* __restrict first = list.first().data();
    const std::int32_t* __restrict partner = list.partner().data();
    const std::uint8_t* __restrict image = list.image().data();
    const double* shift = input.image_shift.data();
    const double rate[3] = {input.strain_rate[0], input.strain_rate[1], input.strain_rate[2]};
    const Law law = law_;  // a local copy: its parameters stay in registers

    // Captured by value: the array pointers stay in registers instead of being reloaded from
    // the closure after every store (which the compiler cannot prove they do not alias).
    for_each_particle(n, [=](std::size_t i) {
      double fi[3] = {0.0, 0.0, 0.0};
      for (std::int32_t k = first[i]; k < first[i + 1]; ++k) {
        typename PairKernel<Law>::Result pair;
        const std::size_t p = static_cast<std::size_t>(k);
        if (PairKernel<Law>::evaluate(law, x, v, radius, mass, i,
                                      static_cast<std::size_t>(partner[p]), shift + 3 * image[p],
                                      rate, pair)) {
          for (int a = 0; a < 3; ++a) {
            const double component = pair.unit_scale * pair.branch[a];
            fp[3 * p + a] = component;
            fi[a] += component;
          }
        } else {
          for (int a = 0; a < 3; ++a) fp[3 * p + a] = 0.0;
        }
      }
      for (int a = 0; a < 3; ++a) f[3 * i + a] = fi[a];
    });
  }

  ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const override {
    const NeighborList& list = input.list;
    const double rate[3] = {input.strain_rate[0], input.strain_rate[1], input.strain_rate[2]};
    ContactList out;
    for (std::size_t i = 0; i < particles.size(); ++i)
      for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k) {
        const std::size_t p = static_cast<std::size_t>(k);
        const std::size_t j = static_cast<std::size_t>(list.partner()[p]);
        typename PairKernel<Law>::Result pair;
        if (!PairKernel<Law>::evaluate(law_, particles.position.data(), particles.velocity.data(),
                                       particles.radius.data(), particles.mass.data(), i, j,
                                       input.image_shift.data() + 3 * list.image()[p], rate, pair))
          continue;
        Contact contact;
        contact.i = static_cast<std::int32_t>(i);
        contact.j = static_cast<std::int32_t>(j);
        contact.branch = Vec3(pair.branch[0], pair.branch[1], pair.branch[2]);
        contact.overlap = pair.overlap;
        contact.normal_force = pair.normal_force;
        out.push_back(contact);
      }
    return out;
  }

  const char* name() const override { return law_.name(); }

 private:
  Law law_;
};

// Pass 2: reaction of the pairs naming j as partner, in increasing pair order, then the body
// effects.
class BodyPass {
 public:
  virtual ~BodyPass() = default;
  virtual void compute(const ForceInput& input, const std::vector<double>& velocity,
                       ParticleArrays& particles, const std::vector<double>& pair_force) const = 0;
  // The same after the cluster kernel (engine/cluster_kernel.hpp): each particle's reactions
  // already summed, in its slot of scratch.reaction (ClusterScratch::kSlot doubles, the first
  // three), which it zeroes as it reads it (the kernel's next run adds into zeroed slots). With
  // input.next_first_half, each chunk of clusters then takes the next step's first half, staged
  // into scratch.operands (first_half_of_clusters).
  virtual void apply(const ForceInput& input, const std::vector<double>& velocity,
                     ParticleArrays& particles, ClusterScratch& scratch) const = 0;
  virtual std::string names() const = 0;  // " + background_damping + gravity"
};

template <class... Body>
class BodyPassOf final : public BodyPass {
 public:
  explicit BodyPassOf(const Scene& scene) : body_(*scene.effect<Body>()...) {}

  void compute(const ForceInput& input, const std::vector<double>& velocity,
               ParticleArrays& particles, const std::vector<double>& pair_force) const override {
    const double* __restrict fp = pair_force.data();
    const std::int32_t* __restrict partner_first = input.list.partner_first().data();
    const std::int32_t* __restrict partner_pairs = input.list.partner_pairs().data();
    finish(input, velocity, particles, [=](std::size_t j, double reaction[3]) {
      sum_over_partner_pairs(partner_first, partner_pairs, j, fp, reaction);
    });
  }

  void apply(const ForceInput& input, const std::vector<double>& velocity,
             ParticleArrays& particles, ClusterScratch& scratch) const override {
    double* __restrict sums = scratch.reaction.data();
    const auto reaction_of = [=](std::size_t j, double out[3]) {
      double* slot = sums + ClusterScratch::kSlot * j;
      for (std::size_t a = 0; a < 3; ++a) out[a] = slot[a];
      for (std::size_t a = 0; a < ClusterScratch::kSlot; ++a) slot[a] = 0.0;
    };
    if (!input.next_first_half) {
      finish(input, velocity, particles, reaction_of);
      return;
    }
    if (input.kick_time_step <= 0 || !scratch.can_stage(input.list))
      throw Error("force loop: the next first half needs this step's kick and staged operands");
    const Completion c = completion_of(input, velocity, particles);
    const FirstHalfStep& next = *input.next_first_half;
    double* operands = scratch.operands.data();
    const std::size_t n = particles.size();
    const double largest = max_over_cluster_chunks(n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t j = ClusterPairs::kWidth * begin;
           j < std::min(n, ClusterPairs::kWidth * end); ++j)
        complete<true>(c, reaction_of, j);
      return first_half_of_clusters(next, begin, end, operands);
    });
    scratch.staged = true;
    scratch.next_first_half_done = true;
    scratch.next_first_half_largest_displacement2 = largest;
  }

  std::string names() const override {
    std::string out;
    ((out += std::string(" + ") + Body::kName), ...);
    return out;
  }

 private:
  // The arrays a force completion reads and writes (restrict: they do not overlap).
  struct Completion {
    const double* __restrict v;  // the force's velocities
    const double* __restrict mass;
    const double* __restrict inverse_mass;
    double* __restrict kicked;  // particles.velocity
    double* __restrict f;
    double kick;  // s
  };
  static Completion completion_of(const ForceInput& input, const std::vector<double>& velocity,
                                  ParticleArrays& particles) {
    if (input.kick_time_step > 0 && &velocity == &particles.velocity)
      throw Error("force loop: a kick needs the force's velocities in an array of their own");
    return {velocity.data(),           particles.mass.data(),  particles.inverse_mass.data(),
            particles.velocity.data(), particles.force.data(), input.kick_time_step};
  }

  // Each particle's force completed from its reactions (reaction_of(j, out)) and the effects,
  // and its velocity kicked where input.kick_time_step > 0.
  template <class ReactionOf>
  void finish(const ForceInput& input, const std::vector<double>& velocity,
              ParticleArrays& particles, ReactionOf reaction_of) const {
    const Completion c = completion_of(input, velocity, particles);
    const std::int64_t n = static_cast<std::int64_t>(particles.size());
    const auto run = [&]<bool kKick>() {
      for_each_particle(n, [=, this](std::size_t j) { complete<kKick>(c, reaction_of, j); });
    };
    if (c.kick > 0)
      run.template operator()<true>();
    else
      run.template operator()<false>();
  }

  // Particle j's force completed, and with kKick its velocity kicked by c.kick f / m.
  template <bool kKick, class ReactionOf>
  void complete(const Completion& c, ReactionOf reaction_of, std::size_t j) const {
    double reaction[3];
    reaction_of(j, reaction);
    add_reaction_and_effects(reaction, c.mass[j], c.v + 3 * j, c.f + 3 * j);
    if constexpr (kKick)
      for (std::size_t a = 0; a < 3; ++a)
        c.kicked[3 * j + a] += c.kick * c.f[3 * j + a] * c.inverse_mass[j];
  }

  // f_j -= its reactions, then the listed effects' forces.
  void add_reaction_and_effects(const double* reaction, double mass, const double* v,
                                double* fj) const {
    for (int a = 0; a < 3; ++a) fj[a] -= reaction[a];
    std::apply([&](const Body&... effect) { (effect.add_force(mass, v, fj), ...); }, body_);
  }

  std::tuple<Body...> body_;  // only the listed effects hold data
};

// Pass 1 on the cluster-pair layout instead (engine/cluster_kernel.hpp): each particle's own
// normal forces and its partners' reaction sums, for BodyPass::apply.
class ClusterPass {
 public:
  virtual ~ClusterPass() = default;
  virtual void compute(const ForceInput& input, const std::vector<double>& velocity,
                       ParticleArrays& particles, ClusterScratch& scratch) const = 0;
};

template <class Law>
class ClusterPassOf final : public ClusterPass {
 public:
  explicit ClusterPassOf(const Law& law) : law_(law) {}
  void compute(const ForceInput& input, const std::vector<double>& velocity,
               ParticleArrays& particles, ClusterScratch& scratch) const override {
    cluster_kernel::normal_forces(law_, input, velocity, particles, scratch);
  }

 private:
  Law law_;
};

class ComposedForceLoop final : public ForceLoop {
 public:
  // With `cluster`, pass 1 runs on the cluster layout (a frictionless scene only: the
  // tangential pass reads the per-pair forces, which the cluster pass does not store); contacts()
  // and largest_relative_overlap() stay on the list pass.
  ComposedForceLoop(std::unique_ptr<PairPass> pair, std::unique_ptr<TangentialPass> tangential,
                    std::unique_ptr<BodyPass> body, std::unique_ptr<ClusterPass> cluster = nullptr)
      : pair_(std::move(pair)),
        tangential_(std::move(tangential)),
        body_(std::move(body)),
        cluster_(std::move(cluster)) {
    if (cluster_ && tangential_)
      throw Error("force loop: the cluster pass is for frictionless scenes only");
    description_ = pair_->name() + (tangential_ ? std::string(" + ") + tangential_->name() : "") +
                   body_->names();
  }

  void compute(const ForceInput& input, const std::vector<double>& velocity,
               ParticleArrays& particles, PairArrays& pairs) const override {
    if (cluster_) {
      cluster_->compute(input, velocity, particles, pairs.cluster);
      body_->apply(input, velocity, particles, pairs.cluster);
      return;
    }
    pair_->compute(input, velocity, particles, pairs.force);
    if (tangential_) tangential_->compute(input, velocity, particles, pairs);
    body_->compute(input, velocity, particles, pairs.force);
  }
  ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const override {
    ContactList out = pair_->contacts(input, particles);
    if (tangential_) tangential_->add_to(out, input, particles);
    return out;
  }
  double largest_relative_overlap(const ForceInput& input,
                                  const ParticleArrays& particles) const override {
    const NeighborList& list = input.list;
    const double* __restrict x = particles.position.data();
    const double* __restrict radius = particles.radius.data();
    const std::int32_t* __restrict first = list.first().data();
    const std::int32_t* __restrict partner = list.partner().data();
    const std::uint8_t* __restrict image = list.image().data();
    const double* shift = input.image_shift.data();
    return max_over_particles(static_cast<std::int64_t>(particles.size()), [=](std::size_t i) {
      double largest = 0.0;
      for (std::int32_t k = first[i]; k < first[i + 1]; ++k) {
        const std::size_t p = static_cast<std::size_t>(k);
        const std::size_t j = static_cast<std::size_t>(partner[p]);
        double l[3], distance;
        if (!touching_branch(x, radius, i, j, shift + 3 * image[p], l, distance)) continue;
        largest = std::max(
            largest, relative_overlap(radius[i] + radius[j] - distance, radius[i], radius[j]));
      }
      return largest;
    });
  }
  bool frictional() const override { return tangential_ != nullptr; }
  bool clustered() const override { return cluster_ != nullptr; }
  const std::string& description() const override { return description_; }

 private:
  std::unique_ptr<PairPass> pair_;
  std::unique_ptr<TangentialPass> tangential_;  // none for a frictionless scene
  std::unique_ptr<BodyPass> body_;
  std::unique_ptr<ClusterPass> cluster_;  // none: pass 1 on the list
  std::string description_;
};

// The pass of the scene's law (a PairPassOf a normal law, a TangentialPassOf a tangential
// one): the first class of the list that it is.
template <template <class> class PassOf, class Pass, class Interface, class... Arguments>
std::unique_ptr<Pass> select_law(const Interface& law, LawList<>, const Arguments&...) {
  throw Error(std::string("force loop: the engine has no pass for the contact law '") + law.name() +
              "' (list its class in scene/laws/registry.hpp)");
}
template <template <class> class PassOf, class Pass, class Interface, class Next, class... Rest,
          class... Arguments>
std::unique_ptr<Pass> select_law(const Interface& law, LawList<Next, Rest...>,
                                 const Arguments&... arguments) {
  if (const auto* concrete = dynamic_cast<const Next*>(&law))
    return std::make_unique<PassOf<Next>>(*concrete, arguments...);
  return select_law<PassOf, Pass>(law, LawList<Rest...>{}, arguments...);
}

// Walks the optional effects, keeping those the scene lists, and instantiates the body pass for
// the chosen set: every subset is compiled here, once.
template <class... Chosen>
std::unique_ptr<BodyPass> select_body(const Scene& scene, EffectList<>) {
  // An effect the list lacks is an error, never dropped physics.
  if (sizeof...(Chosen) != scene.effects.size())
    for (const auto& listed : scene.effects)
      if (((std::string(listed->name()) != Chosen::kName) && ...))
        throw Error(std::string("force loop: the engine has no pass for the effect '") +
                    listed->name() + "' (list its class in scene/effects/registry.hpp)");
  return std::make_unique<BodyPassOf<Chosen...>>(scene);
}
template <class... Chosen, class Next, class... Rest>
std::unique_ptr<BodyPass> select_body(const Scene& scene, EffectList<Next, Rest...>) {
  if (scene.effect<Next>()) return select_body<Chosen..., Next>(scene, EffectList<Rest...>{});
  return select_body<Chosen...>(scene, EffectList<Rest...>{});
}

// Whether Law has a lane form: its force_of taken on a register of doubles (the cluster kernel's).
template <class Law>
constexpr bool kHasLaneForm = requires(const Law& law, cluster_kernel::Lanes::V lanes) {
  law.force_of(lanes, lanes);
};

// The cluster pass of the scene's normal law, if the law has a lane form; none otherwise.
template <class Interface>
std::unique_ptr<ClusterPass> select_cluster_pass(const Interface&, LawList<>) {
  return nullptr;
}
template <class Interface, class Next, class... Rest>
std::unique_ptr<ClusterPass> select_cluster_pass(const Interface& law, LawList<Next, Rest...>) {
  if (const auto* concrete = dynamic_cast<const Next*>(&law)) {
    if constexpr (kHasLaneForm<Next>)
      return std::make_unique<ClusterPassOf<Next>>(*concrete);
    else
      return nullptr;
  }
  return select_cluster_pass(law, LawList<Rest...>{});
}

// The force loop of `scene` from the given lists of laws and effects: make_force_loop's are the
// registered ones (scene/laws/registry.hpp, scene/effects/registry.hpp); a test may add one.
// PairLayout::cluster takes the cluster pass where it applies (a frictionless scene, a law with
// a lane form, a processor with AVX-512), PairLayout::list never.
template <class Normal, class Tangential, class Effects = BodyEffects>
std::unique_ptr<ForceLoop> make_force_loop_of(const Scene& scene,
                                              PairLayout layout = PairLayout::list) {
  if (!scene.normal) throw Error("force loop: the scene '" + scene.name + "' has no normal law");
  const bool clustered =
      layout == PairLayout::cluster && !scene.tangential && cluster_kernel_supported();
  return std::make_unique<ComposedForceLoop>(
      select_law<PairPassOf, PairPass>(*scene.normal, Normal{}),
      scene.tangential ? select_law<TangentialPassOf, TangentialPass>(
                             *scene.tangential, Tangential{}, scene.spin_drag())
                       : nullptr,
      select_body<>(scene, Effects{}),
      clustered ? select_cluster_pass(*scene.normal, Normal{}) : nullptr);
}

}  // namespace anisogran::force_passes
