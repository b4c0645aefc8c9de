#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "engine/contact_history.hpp"
#include "engine/contacts.hpp"
#include "engine/parallel.hpp"
#include "measures/energy.hpp"
#include "measures/packing.hpp"

namespace anisogran {

namespace {

double mean_radius_of(const std::vector<double>& radius) {
  if (radius.empty()) throw Error("simulation: the state has no particles");
  return std::accumulate(radius.begin(), radius.end(), 0.0) / static_cast<double>(radius.size());
}

// Steps needed to cover `duration` with steps of dt; a ratio within round-off of an integer
// is not rounded up to one more step.
std::int64_t steps_for(double duration, double dt) {
  const double ratio = duration / dt;
  const double nearest = std::nearbyint(ratio);
  if (std::fabs(ratio - nearest) <= 1e-9 * std::max(1.0, nearest))
    return static_cast<std::int64_t>(nearest);
  return static_cast<std::int64_t>(std::ceil(ratio));
}

// The particle of the smallest mass: two of it make the fastest pair, whose contact duration the
// time step resolves.
std::size_t lightest_particle(const std::vector<double>& mass) {
  return static_cast<std::size_t>(std::min_element(mass.begin(), mass.end()) - mass.begin());
}

// The rotations' kick w += (dt/2) torque / I (a frictional scene's); with `predict`, first the
// predicted full-step w_p = w + dt torque / I that the tangential dashpot sees, as for v.
void kick_rotations(ParticleArrays& particles, double half_dt, bool predict) {
  double* __restrict w = particles.angular_velocity.data();
  double* __restrict w_predicted = particles.predicted_angular_velocity.data();
  const double* __restrict torque = particles.torque.data();
  const double* __restrict inverse_inertia = particles.inverse_inertia.data();
  for_each_particle(static_cast<std::int64_t>(particles.size()), [&](std::size_t i) {
    for (int a = 0; a < 3; ++a) {
      const std::size_t c = 3 * i + static_cast<std::size_t>(a);
      const double kick = half_dt * torque[c] * inverse_inertia[i];
      if (predict) w_predicted[c] = w[c] + 2.0 * kick;
      w[c] += kick;
    }
  });
}

// The run of a new Simulation: at the state's step and time, the box held (no path yet) from
// there; the time step is chosen afterwards.
RunState run_at(const PackingState& state) {
  RunState run;
  run.path_start_lengths = state.box.lengths;
  run.path_start_strain = state.box.strain;
  run.time = run.time_base = state.time;
  run.step = run.step_base = run.path_start_step = state.step;
  return run;
}

}  // namespace

Simulation::Simulation(const PackingState& state, const Scene& scene,
                       const SimulationOptions& options)
    : scene_(scene),
      options_(options),
      force_loop_(make_force_loop(scene, options.pair_layout)),
      particles_(ParticleArrays::from(state.particles)),
      list_(options.skin() * mean_radius_of(state.particles.radius)),
      box_(state.box),
      run_(run_at(state)),
      scene_yaml_(state.scene_yaml.empty() ? scene.yaml : state.scene_yaml),
      provenance_(state.provenance) {
  if (!box_.lengths.allFinite() || !(box_.lengths.minCoeff() > 0))
    throw Error("simulation: box lengths must be finite and positive");
  if (options.check_interval < 1)
    throw Error("simulation: check_interval " + std::to_string(options.check_interval) +
                "; expected >= 1");
  if (options.reorder_interval < 0) throw Error("simulation: reorder_interval must be >= 0");
  const std::size_t lightest = lightest_particle(particles_.mass);
  run_.time_step = options.time_step ? *options.time_step
                                     : anisogran::time_step(scene, particles_.radius[lightest],
                                                            particles_.mass[lightest]);
  if (!(run_.time_step > 0) || !std::isfinite(run_.time_step))
    throw Error("simulation: time step " + std::to_string(run_.time_step) + " s; expected > 0");
  if (force_loop_->frictional()) {
    // A state without angular velocities (a version-1 file, a new gas) starts at rest.
    particles_.enable_rotation(flat_vectors(state.particles.angular_velocity));
  }
  rebuild(&state.contact_history);
  compute_forces();
  // Coincident centres would give 0/0 forces that the blow-up check reports only later, with
  // advice about the time step; name them now.
  require_distinct_centres(force_loop_->contacts(force_input(), particles_), particles_.id,
                           particles_.radius);
}

Simulation::~Simulation() = default;

double Simulation::smallest_contact_duration() const {
  const std::size_t lightest = lightest_particle(particles_.mass);
  const ContactPair pair =
      ContactPair::equal(particles_.radius[lightest], particles_.mass[lightest]);
  const double normal = scene_.normal->contact_duration(pair);
  return scene_.tangential ? std::min(normal, scene_.tangential->contact_duration(pair)) : normal;
}

void Simulation::set_strain_path(const StrainPath& path) {
  run_.path = path;
  run_.path_start_step = run_.step;
  run_.path_start_lengths = box_.lengths;
  run_.path_start_strain = box_.strain;
  run_.path_steps = path.empty() ? 0 : steps_for(path.duration(), run_.time_step);
  run_.rate = run_.path.rate(0.0);
  run_.lowest_undriven_energy.reset();
  compute_forces();  // the dashpot sees the new streaming velocity from the first kick
}

std::int64_t Simulation::path_steps_left() const {
  return std::max<std::int64_t>(0, run_.path_steps - (run_.step - run_.path_start_step));
}

void Simulation::set_time_step(double dt) {
  if (path_steps_left() > 0)
    throw Error("simulation: the time step cannot change while a strain path is followed");
  if (!(dt > 0) || !std::isfinite(dt))
    throw Error("simulation: time step " + std::to_string(dt) + " s; expected > 0");
  run_.time_base = run_.time;
  run_.step_base = run_.step;
  run_.time_step = dt;
  run_.lowest_undriven_energy.reset();
}

void Simulation::set_observer(std::int64_t every, std::function<void(const Simulation&)> observer) {
  if (every < 0) throw Error("simulation: observer interval must be >= 0");
  observer_every_ = every;
  observer_ = std::move(observer);
}

void Simulation::advance(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step_once(/*another_follows=*/s + 1 < steps);
}

std::int64_t Simulation::advance_until(const std::function<bool(const Simulation&)>& stop,
                                       std::int64_t check_every, std::int64_t max_steps) {
  if (check_every < 1) throw Error("simulation: check interval must be >= 1 step");
  std::int64_t done = 0;
  while (done < max_steps && !stop(*this)) {
    const std::int64_t chunk = std::min(check_every, max_steps - done);
    advance(chunk);
    done += chunk;
  }
  return done;
}

Vec3 Simulation::lengths_at(std::int64_t step, Vec3& strain, Vec3& rate) const {
  // Closed form from the path start: L = L_start exp(-eps(t)) with eps evaluated afresh, so the
  // volume of an isochoric path is exact to round-off after any number of steps.
  const std::int64_t into_path = step - run_.path_start_step;
  if (run_.path.empty() || into_path >= run_.path_steps) {
    const Vec3 eps = run_.path.strain(run_.path.duration());
    strain = run_.path_start_strain + eps;
    rate = Vec3::Zero();
    return run_.path_start_lengths.array() * (-eps.array()).exp();
  }
  const double t = static_cast<double>(into_path) * run_.time_step;
  const Vec3 eps = run_.path.strain(t);
  strain = run_.path_start_strain + eps;
  rate = run_.path.rate(t);
  return run_.path_start_lengths.array() * (-eps.array()).exp();
}

Simulation::StepStart Simulation::step_start(std::int64_t step) {
  StepStart start;
  start.lengths = lengths_at(step, start.strain, start.rate);
  const Vec3 stretch = start.lengths.array() / list_.reference_lengths().array();
  start.first_half = {particles_.size(),
                      0.5 * run_.time_step,
                      run_.time_step,
                      {start.lengths[0] / box_.lengths[0], start.lengths[1] / box_.lengths[1],
                       start.lengths[2] / box_.lengths[2]},
                      {stretch[0], stretch[1], stretch[2]},
                      particles_.position.data(),
                      particles_.velocity.data(),
                      particles_.predicted_velocity.data(),
                      particles_.force.data(),
                      particles_.inverse_mass.data(),
                      list_.reference_position().data()};
  return start;
}

void Simulation::step_once(bool another_follows) {
  const std::int64_t n = static_cast<std::int64_t>(particles_.size());
  const StepStart start = step_start(run_.step + 1);
  const double half_dt = 0.5 * run_.time_step, dt = run_.time_step;
  // On the cluster layout the first half step runs in the kernel's registers and writes the new
  // positions and predicted velocities into its operands too, sparing it a pass over the
  // particles (a rebuild below makes them anew); the last step's force loop may have run it
  // already (below).
  ClusterScratch& cluster = pairs_.cluster;
  double max_displacement2;
  if (cluster.next_first_half_done) {
    max_displacement2 = cluster.next_first_half_largest_displacement2;
    cluster.next_first_half_done = false;
  } else {
    const FirstHalfStep& step = start.first_half;
    double* staged = cluster.can_stage(list_) ? cluster.operands.data() : nullptr;
    max_displacement2 =
        staged ? first_half_step_staged(step, staged)
               : max_over_particles(n, [&step](std::size_t i) { return first_half_step(step, i); });
    cluster.staged = staged != nullptr;
  }
  box_.lengths = start.lengths;
  box_.strain = start.strain;
  run_.rate = start.rate;
  ++run_.step;
  run_.time = run_.time_base + static_cast<double>(run_.step - run_.step_base) * run_.time_step;
  if (particles_.rotates()) kick_rotations(particles_, half_dt, /*predict=*/true);
  if (!list_.valid(max_displacement2, box_.lengths)) rebuild();
  ForceInput input = force_input();
  input.history_time_step = dt;    // this step's slip joins the contact history
  input.kick_time_step = half_dt;  // the second kick, in the force loop's last pass
  const bool checked = run_.step % options_.check_interval == 0;
  const bool observed = observer_every_ > 0 && observer_ && run_.step % observer_every_ == 0;
  // The next step's first half in the same last pass (one pass over the particles less), where
  // nothing between the two steps reads the state: not the blow-up check, an observer, a
  // caller after advance(), nor the rotations' kick.
  StepStart next;
  if (another_follows && !checked && !observed && !particles_.rotates()) {
    next = step_start(run_.step + 1);
    input.next_first_half = &next.first_half;
  }
  force_loop_->compute(input, particles_.predicted_velocity, particles_, pairs_);
  if (particles_.rotates()) kick_rotations(particles_, half_dt, /*predict=*/false);
  if (checked) check_blow_up();
  if (observed) observer_(*this);
}

void Simulation::rebuild(const ContactHistory* initial) {
  const bool reorder =
      options_.reorder_interval > 0 && list_.builds() % options_.reorder_interval == 0;
  if (!force_loop_->frictional()) {
    list_.build(particles_, box_.lengths, reorder);
    return;
  }
  // The history of the old list's pairs, keyed by particle ids, carried to the new list's.
  const ContactHistory carried =
      initial ? *initial : keyed_history(list_, particles_, pairs_.tangential_displacement);
  list_.build(particles_, box_.lengths, reorder);
  pairs_.tangential_displacement = listed_history(carried, list_, particles_);
}

ForceInput Simulation::force_input() const {
  ForceInput input{list_, NeighborList::image_shifts(box_.lengths), run_.rate};
  if (force_loop_->frictional()) input.tangential_displacement = &pairs_.tangential_displacement;
  return input;
}

void Simulation::compute_forces() {
  force_loop_->compute(force_input(), particles_.velocity, particles_, pairs_);
}

std::string Simulation::describe(std::size_t i) const {
  std::ostringstream out;
  out << "particle id " << particles_.id[i] << " (radius " << particles_.radius[i] << " m)";
  return out.str();
}

void Simulation::check_blow_up() {
  const std::size_t n = particles_.size();
  std::ostringstream advice;
  advice << " at step " << run_.step << " (time step " << run_.time_step
         << " s); the run is unstable: reduce the time step (scene "
            "time_step.fraction_of_contact_duration) or the driving rate";
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      const std::size_t c = 3 * i + static_cast<std::size_t>(a);
      if (!std::isfinite(particles_.position[c]) || !std::isfinite(particles_.velocity[c]) ||
          !std::isfinite(particles_.force[c]) ||
          (particles_.rotates() && (!std::isfinite(particles_.angular_velocity[c]) ||
                                    !std::isfinite(particles_.torque[c]))))
        throw Error("simulation: non-finite position, velocity or force of " + describe(i) +
                    advice.str());
    }
  // An undriven run needs the contact list for its energy, and takes the largest overlap from
  // it; a driven one takes the largest overlap in one parallel pass (no allocation, no serial
  // pass over the pairs) and builds the list only to name a pair over the limit.
  const bool driven = run_.rate != Vec3::Zero() || scene_.driven_by_effects();
  const bool list_needed =
      !driven || force_loop_->largest_relative_overlap(force_input(), particles_) >
                     options_.relative_overlap_limit;
  const ContactList touching =
      list_needed ? force_loop_->contacts(force_input(), particles_) : ContactList{};
  for (const Contact& contact : touching) {
    const std::size_t i = static_cast<std::size_t>(contact.i);
    const std::size_t j = static_cast<std::size_t>(contact.j);
    const double ratio =
        relative_overlap(contact.overlap, particles_.radius[i], particles_.radius[j]);
    if (ratio > options_.relative_overlap_limit) {
      std::ostringstream out;
      out << "simulation: overlap " << contact.overlap << " m of " << describe(i) << " and "
          << describe(j) << " is " << ratio << " of the smaller radius (limit "
          << options_.relative_overlap_limit << ")" << advice.str();
      throw Error(out.str());
    }
  }
  if (driven) {
    run_.lowest_undriven_energy.reset();
    return;
  }
  const double energy =
      kinetic_energy() + anisogran::elastic_energy(touching, particles_.radius, *scene_.normal);
  if (run_.lowest_undriven_energy &&
      energy > (1.0 + options_.max_energy_growth) * *run_.lowest_undriven_energy) {
    std::ostringstream out;
    out << "simulation: total energy grew from " << *run_.lowest_undriven_energy << " J to "
        << energy << " J without driving (limit " << 1.0 + options_.max_energy_growth << " times)"
        << advice.str();
    throw Error(out.str());
  }
  run_.lowest_undriven_energy = std::min(energy, run_.lowest_undriven_energy.value_or(energy));
}

// Member by member only where the Simulation keeps a member otherwise than it is saved: the
// particles' arrays live in ParticleArrays and PairArrays beside arrays that are not saved (radii,
// masses, predicted velocities), the tangential ones only with a tangential law, and the list
// keeps its own (NeighborList::saved()). The box and the run (RunState) are kept as they are
// saved and copied whole.
EngineState Simulation::engine_state() const {
  EngineState out;
  out.input_index = particles_.input_index;
  out.position = particles_.position;
  out.velocity = particles_.velocity;
  out.force = particles_.force;
  if (particles_.rotates()) {
    out.angular_velocity = particles_.angular_velocity;
    out.torque = particles_.torque;
    out.tangential_displacement = pairs_.tangential_displacement;
  }
  out.box = box_;
  out.run = run_;
  out.list = list_.saved();
  return out;
}

// The mirror of engine_state(), after checking that the saved run fits this one; the particles'
// members that are not saved (radii, masses, ids) are first permuted into the saved order.
void Simulation::restore(const EngineState& saved) {
  const std::size_t n = particles_.size();
  if (saved.input_index.size() != n || saved.position.size() != 3 * n ||
      saved.velocity.size() != 3 * n || saved.force.size() != 3 * n)
    throw Error("simulation: the saved run has " + std::to_string(saved.input_index.size()) +
                " particles, this one " + std::to_string(n));
  std::vector<std::int32_t> now_at(n, -1);  // input index -> current internal index
  for (std::size_t k = 0; k < n; ++k)
    now_at[static_cast<std::size_t>(particles_.input_index[k])] = static_cast<std::int32_t>(k);
  std::vector<std::int32_t> order(n);
  std::vector<bool> taken(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t input = saved.input_index[k];
    if (input < 0 || static_cast<std::size_t>(input) >= n || taken[static_cast<std::size_t>(input)])
      throw Error("simulation: the saved run's particle order is not a permutation");
    taken[static_cast<std::size_t>(input)] = true;
    order[k] = now_at[static_cast<std::size_t>(input)];
  }
  if (!saved.box.lengths.allFinite() || !(saved.box.lengths.minCoeff() > 0) ||
      !(saved.run.time_step > 0))
    throw Error("simulation: the saved run has no valid box or time step");
  if (particles_.rotates() &&
      (saved.angular_velocity.size() != 3 * n || saved.torque.size() != 3 * n ||
       saved.tangential_displacement.size() != 3 * saved.list.partner.size()))
    throw Error(
        "simulation: the scene has a tangential law but the saved run has no angular "
        "velocities, torques and contact history for its particles and pairs");
  list_.restore(saved.list, n);
  particles_.permute(order);
  particles_.position = saved.position;
  particles_.velocity = saved.velocity;
  particles_.force = saved.force;
  if (particles_.rotates()) {
    particles_.angular_velocity = saved.angular_velocity;
    particles_.torque = saved.torque;
    pairs_.tangential_displacement = saved.tangential_displacement;
  }
  box_ = saved.box;
  run_ = saved.run;
}

PackingState Simulation::state() const {
  PackingState out;
  out.box = box_;
  particles_.to(out.particles);
  for (Vec3& position : out.particles.position) position = box_.wrap(position);
  out.scene_yaml = scene_yaml_;
  out.step = run_.step;
  out.time = run_.time;
  out.provenance = provenance_;
  if (particles_.rotates())
    out.contact_history = keyed_history(list_, particles_, pairs_.tangential_displacement);
  return out;
}

ContactList Simulation::contacts() const {
  return in_input_order(force_loop_->contacts(force_input(), particles_), particles_);
}

double Simulation::kinetic_energy() const {
  double twice = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    double v2 = 0;
    for (int a = 0; a < 3; ++a)
      v2 += particles_.velocity[3 * i + a] * particles_.velocity[3 * i + a];
    twice += particles_.mass[i] * v2;
  }
  if (particles_.rotates())
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      double w2 = 0;
      for (int a = 0; a < 3; ++a)
        w2 += particles_.angular_velocity[3 * i + a] * particles_.angular_velocity[3 * i + a];
      twice += w2 / particles_.inverse_inertia[i];
    }
  return 0.5 * twice;
}

double Simulation::elastic_energy() const {
  return anisogran::elastic_energy(force_loop_->contacts(force_input(), particles_),
                                   particles_.radius, *scene_.normal);
}

double Simulation::max_unbalanced_force() const {
  double max2 = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    double f2 = 0;
    for (int a = 0; a < 3; ++a) f2 += particles_.force[3 * i + a] * particles_.force[3 * i + a];
    max2 = std::max(max2, f2);
  }
  return std::sqrt(max2);
}

double Simulation::mean_contact_force() const {
  const ContactList touching = force_loop_->contacts(force_input(), particles_);
  if (touching.empty()) return 0.0;
  double sum = 0;
  for (const Contact& contact : touching) sum += std::fabs(contact.normal_force);
  return sum / static_cast<double>(touching.size());
}

Vec3 Simulation::momentum() const {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < particles_.size(); ++i)
    for (int a = 0; a < 3; ++a) p[a] += particles_.mass[i] * particles_.velocity[3 * i + a];
  return p;
}

double Simulation::power() const {
  double sum = 0;
  for (std::size_t c = 0; c < particles_.velocity.size(); ++c)
    sum += particles_.force[c] * particles_.velocity[c];
  return sum;
}

void Simulation::mix_velocities(double alpha) {
  double v2 = 0, f2 = 0;
  for (std::size_t c = 0; c < particles_.velocity.size(); ++c) {
    v2 += particles_.velocity[c] * particles_.velocity[c];
    f2 += particles_.force[c] * particles_.force[c];
  }
  if (!(f2 > 0)) return;  // no force: nothing to steer towards
  const double steer = alpha * std::sqrt(v2 / f2);
  for (std::size_t c = 0; c < particles_.velocity.size(); ++c)
    particles_.velocity[c] = (1.0 - alpha) * particles_.velocity[c] + steer * particles_.force[c];
}

void Simulation::zero_velocities() {
  std::fill(particles_.velocity.begin(), particles_.velocity.end(), 0.0);
  std::fill(particles_.angular_velocity.begin(), particles_.angular_velocity.end(), 0.0);
}

}  // namespace anisogran
