#include "core/state_io.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <numeric>
#include <unordered_map>

#include "core/hdf5_file.hpp"

namespace anisogran {

namespace {

constexpr const char* kFormat = "packing-state";

using Fail = std::function<void(const std::string& object, const std::string& problem)>;

// Shortest text that reads back as the same double, so that a message shows
// exactly the value that failed (e.g. a position equal to L, not "0.001").
std::string number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string particle(const PackingState& state, std::size_t i) {
  return "particle " + std::to_string(i) + " (id " + std::to_string(state.particles.id[i]) + ")";
}

const char* const kAxis[3] = {"x", "y", "z"};

// The value rules of docs/format.md, shared by the reader (a file is refused)
// and the writer (a state that would be refused is never written).
void check_values(const PackingState& state, const Fail& fail) {
  const Particles& particles = state.particles;
  const PeriodicBox& box = state.box;
  if (state.step < 0)
    fail("attribute 'step' of /", "expected >= 0, found " + std::to_string(state.step));
  if (!std::isfinite(state.time) || state.time < 0.0)
    fail("attribute 'time' of /", "expected a finite time >= 0 s, found " + number(state.time));
  if (particles.size() == 0) fail("dataset /particles/radius", "no particles, expected N >= 1");

  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(box.lengths[a]) || box.lengths[a] <= 0.0)
      fail("dataset /box/lengths", std::string("L_") + kAxis[a] + " = " + number(box.lengths[a]) +
                                       ": expected a finite length > 0 m");
    if (!std::isfinite(box.strain[a]))
      fail("dataset /box/strain",
           std::string(kAxis[a]) + " component = " + number(box.strain[a]) + ": expected finite");
  }

  double largest_radius = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double radius = particles.radius[i];
    if (!std::isfinite(radius) || radius <= 0.0)
      fail("dataset /particles/radius", particle(state, i) + ": radius = " + number(radius) +
                                            ": expected a finite radius > 0 m");
    largest_radius = std::max(largest_radius, radius);
  }
  // Minimum image finds every contact only while no two images of a particle
  // can touch the same particle: L > 2 * (largest contact distance = d_max).
  const double largest_diameter = 2.0 * largest_radius;
  for (int a = 0; a < 3; ++a)
    if (box.lengths[a] <= 2.0 * largest_diameter)
      fail("dataset /box/lengths",
           std::string("L_") + kAxis[a] + " = " + number(box.lengths[a]) +
               " m is not larger than twice the largest diameter (2 * " + number(largest_diameter) +
               " m): the minimum-image convention would miss contacts; use a larger box");

  std::unordered_map<std::int64_t, std::size_t> index_of_id;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double mass = particles.mass[i];
    if (!std::isfinite(mass) || mass <= 0.0)
      fail("dataset /particles/mass",
           particle(state, i) + ": mass = " + number(mass) + ": expected a finite mass > 0 kg");
    for (int a = 0; a < 3; ++a) {
      const double position = particles.position[i][a];
      if (!std::isfinite(position) || position < 0.0 || position >= box.lengths[a])
        fail("dataset /particles/position",
             particle(state, i) + ": " + kAxis[a] + " = " + number(position) +
                 ": expected a finite position in [0, " + number(box.lengths[a]) +
                 ") m (wrapped into the box)");
      if (!std::isfinite(particles.velocity[i][a]))
        fail("dataset /particles/velocity", particle(state, i) + ": " + kAxis[a] + " = " +
                                                number(particles.velocity[i][a]) +
                                                ": expected a finite velocity");
    }
    const auto [entry, inserted] = index_of_id.emplace(particles.id[i], i);
    if (!inserted)
      fail("dataset /particles/id", "id " + std::to_string(particles.id[i]) +
                                        " appears twice (particles " +
                                        std::to_string(entry->second) + " and " +
                                        std::to_string(i) + "): expected unique ids");
  }
}

// A frictional state's rotation and contact history (format version 2): one finite angular
// velocity per particle, and history pairs of existing ids, first < second, strictly sorted,
// with finite stretches. A frictionless state has neither.
void check_friction(const PackingState& state, const Fail& fail) {
  const Particles& particles = state.particles;
  const ContactHistory& history = state.contact_history;
  if (particles.angular_velocity.empty()) {
    if (history.size() != 0)
      fail("group /contact_history",
           "a contact history without /particles/angular_velocity: expected both or neither");
    return;
  }
  if (particles.angular_velocity.size() != particles.size())
    fail("dataset /particles/angular_velocity", std::to_string(particles.angular_velocity.size()) +
                                                    " entries, expected one per particle (" +
                                                    std::to_string(particles.size()) + ")");
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(particles.angular_velocity[i][a]))
        fail("dataset /particles/angular_velocity",
             particle(state, i) + ": " + kAxis[a] + " = " +
                 number(particles.angular_velocity[i][a]) +
                 ": expected a finite angular velocity (rad/s)");
  if (history.tangential_displacement.size() != history.ids.size())
    fail("group /contact_history", std::to_string(history.ids.size()) + " id pairs and " +
                                       std::to_string(history.tangential_displacement.size()) +
                                       " displacements: expected one per pair");
  std::unordered_map<std::int64_t, bool> known;
  for (const std::int64_t id : particles.id) known.emplace(id, true);
  for (std::size_t c = 0; c < history.size(); ++c) {
    const auto& ids = history.ids[c];
    const std::string pair = "pair " + std::to_string(c) + " (ids " + std::to_string(ids[0]) +
                             ", " + std::to_string(ids[1]) + ")";
    if (!known.count(ids[0]) || !known.count(ids[1]))
      fail("dataset /contact_history/id_first", pair + ": expected ids of particles of the state");
    if (!(ids[0] < ids[1]) || (c > 0 && !(history.ids[c - 1] < ids)))
      fail("dataset /contact_history/id_first",
           pair + ": expected first id < second id, pairs strictly sorted by (first, second)");
    if (!history.tangential_displacement[c].allFinite())
      fail("dataset /contact_history/tangential_displacement",
           pair + ": expected a finite displacement (m)");
  }
}

// The optional per-particle fields: absent, or one finite entry per particle.
void check_fields(const ParticleFields& fields, std::size_t n, const Fail& fail) {
  if (!fields.contacts.empty() && fields.contacts.size() != n)
    fail("dataset /particles/contacts", std::to_string(fields.contacts.size()) +
                                            " entries, expected one per particle (" +
                                            std::to_string(n) + ")");
  if (fields.stress.empty()) return;
  if (fields.stress.size() != n)
    fail("dataset /particles/stress", std::to_string(fields.stress.size()) +
                                          " entries, expected one per particle (" +
                                          std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i)
    if (!fields.stress[i].allFinite())
      fail("dataset /particles/stress",
           "particle " + std::to_string(i) + ": non-finite stress, expected finite values (Pa)");
}

std::vector<double> flatten(const std::vector<Vec3>& vectors) {
  std::vector<double> flat;
  flat.reserve(3 * vectors.size());
  for (const Vec3& v : vectors) flat.insert(flat.end(), v.data(), v.data() + 3);
  return flat;
}

std::vector<Vec3> unflatten(const std::vector<double>& flat) {
  std::vector<Vec3> vectors(flat.size() / 3);
  for (std::size_t i = 0; i < vectors.size(); ++i)
    vectors[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return vectors;
}

void expect_shape(const hdf5::FileReader& reader, const std::string& dataset,
                  const std::vector<hsize_t>& found, const std::vector<hsize_t>& expected,
                  const std::string& meaning) {
  if (found != expected)
    reader.fail("dataset " + dataset, "expected shape " + (meaning.empty() ? "" : meaning + " = ") +
                                          hdf5::describe_shape(expected) + ", found " +
                                          hdf5::describe_shape(found));
}

Vec3 read_vec3(const hdf5::FileReader& reader, const std::string& dataset) {
  const auto array = reader.float64_dataset(dataset);
  expect_shape(reader, dataset, array.shape, {3}, "");
  return Vec3(array.values[0], array.values[1], array.values[2]);
}

}  // namespace

void check_state_values(const PackingState& state, const std::string& context) {
  check_values(state, [&](const std::string& object, const std::string& problem) {
    throw Error(context + ": " + object + ": " + problem);
  });
}

PackingState read_state(const std::string& path) {
  const hdf5::FileReader reader(path, kFormat, kStateFormatVersion, kOldestStateFormatVersion);
  PackingState state;
  state.step = reader.integer_attribute("/", "step");
  state.time = reader.float_attribute("/", "time");
  state.provenance = reader.provenance();
  state.scene_yaml = reader.string_dataset("/scene");
  state.box.lengths = read_vec3(reader, "/box/lengths");
  state.box.strain = read_vec3(reader, "/box/strain");

  auto radius = reader.float64_dataset("/particles/radius");
  if (radius.shape.size() != 1)
    reader.fail("dataset /particles/radius",
                "expected shape [N], found " + hdf5::describe_shape(radius.shape));
  const hsize_t n = radius.shape[0];
  const std::string per_particle = "[N] (N = " + std::to_string(n) + " from /particles/radius)";
  const std::string per_vector = "[N,3] (N = " + std::to_string(n) + " from /particles/radius)";
  auto id = reader.int64_dataset("/particles/id");
  expect_shape(reader, "/particles/id", id.shape, {n}, per_particle);
  auto mass = reader.float64_dataset("/particles/mass");
  expect_shape(reader, "/particles/mass", mass.shape, {n}, per_particle);
  auto position = reader.float64_dataset("/particles/position");
  expect_shape(reader, "/particles/position", position.shape, {n, 3}, per_vector);
  auto velocity = reader.float64_dataset("/particles/velocity");
  expect_shape(reader, "/particles/velocity", velocity.shape, {n, 3}, per_vector);

  state.particles.id = std::move(id.values);
  state.particles.radius = std::move(radius.values);
  state.particles.mass = std::move(mass.values);
  state.particles.position = unflatten(position.values);
  state.particles.velocity = unflatten(velocity.values);
  // Both or neither (docs/format.md): a history without rotation is a damaged state, not a
  // frictionless one.
  if (reader.version() >= 2 && reader.exists("/contact_history") &&
      !reader.exists("/particles/angular_velocity"))
    reader.fail("group /contact_history",
                "a contact history without /particles/angular_velocity: expected both or neither");
  if (reader.version() >= 2 && reader.exists("/particles/angular_velocity")) {
    auto angular = reader.float64_dataset("/particles/angular_velocity");
    expect_shape(reader, "/particles/angular_velocity", angular.shape, {n, 3}, per_vector);
    state.particles.angular_velocity = unflatten(angular.values);
    auto first = reader.int64_dataset("/contact_history/id_first");
    const hsize_t pairs = first.shape.empty() ? 0 : first.shape[0];
    const std::string per_pair =
        "[C] (C = " + std::to_string(pairs) + " from /contact_history/id_first)";
    auto second = reader.int64_dataset("/contact_history/id_second");
    expect_shape(reader, "/contact_history/id_second", second.shape, {pairs}, per_pair);
    auto stretch = reader.float64_dataset("/contact_history/tangential_displacement");
    expect_shape(reader, "/contact_history/tangential_displacement", stretch.shape, {pairs, 3},
                 "[C,3] (C = " + std::to_string(pairs) + " from /contact_history/id_first)");
    for (hsize_t c = 0; c < pairs; ++c)
      state.contact_history.ids.push_back({first.values[c], second.values[c]});
    state.contact_history.tangential_displacement = unflatten(stretch.values);
  }
  const Fail fail = [&](const std::string& object, const std::string& problem) {
    reader.fail(object, problem);
  };
  check_values(state, fail);
  check_friction(state, fail);
  return state;
}

void write_state(const std::string& path, const PackingState& state) {
  write_state(path, state, ParticleFields{});
}

void write_state(const std::string& path, const PackingState& state, const ParticleFields& fields) {
  const Particles& particles = state.particles;
  const std::size_t n = particles.radius.size();
  if (particles.id.size() != n || particles.mass.size() != n || particles.position.size() != n ||
      particles.velocity.size() != n)
    throw Error(path + ": refusing to write: particle arrays differ in length (radius " +
                std::to_string(n) + ", id " + std::to_string(particles.id.size()) + ", mass " +
                std::to_string(particles.mass.size()) + ", position " +
                std::to_string(particles.position.size()) + ", velocity " +
                std::to_string(particles.velocity.size()) + ")");
  if (state.scene_yaml.empty())
    throw Error(path + ": refusing to write: the state has no scene (scene_yaml is empty)");

  // The format promises wrapped positions; folding a particle that left the
  // box through a face is the same periodic configuration.
  PackingState wrapped = state;
  for (Vec3& position : wrapped.particles.position)
    for (int a = 0; a < 3; ++a)
      if (position[a] < 0.0 || position[a] >= state.box.lengths[a]) {
        position = state.box.wrap(position);
        break;
      }
  check_values(wrapped, [&](const std::string& object, const std::string& problem) {
    throw Error(path + ": refusing to write: " + object + ": " + problem);
  });
  check_fields(fields, n, [&](const std::string& object, const std::string& problem) {
    throw Error(path + ": refusing to write: " + object + ": " + problem);
  });
  check_friction(state, [&](const std::string& object, const std::string& problem) {
    throw Error(path + ": refusing to write: " + object + ": " + problem);
  });
  // Only a frictional state needs version 2: a frictionless one stays a version-1 file that
  // every earlier reader takes.
  const bool frictional = !particles.angular_velocity.empty();

  hdf5::write_file(
      path, kFormat, frictional ? 2 : 1, state.provenance, [&](hdf5::FileWriter& writer) {
        writer.integer_attribute("/", "step", wrapped.step);
        writer.float_attribute("/", "time", wrapped.time);
        writer.string_dataset("/scene", wrapped.scene_yaml);
        const Vec3& lengths = wrapped.box.lengths;
        const Vec3& strain = wrapped.box.strain;
        writer.float64_dataset("/box/lengths", {lengths[0], lengths[1], lengths[2]}, {3});
        writer.float64_dataset("/box/strain", {strain[0], strain[1], strain[2]}, {3});
        writer.int64_dataset("/particles/id", particles.id);
        writer.float64_dataset("/particles/radius", particles.radius, {n});
        writer.float64_dataset("/particles/mass", particles.mass, {n});
        writer.float64_dataset("/particles/position", flatten(wrapped.particles.position), {n, 3});
        writer.float64_dataset("/particles/velocity", flatten(particles.velocity), {n, 3});
        if (frictional) {
          writer.float64_dataset("/particles/angular_velocity", flatten(particles.angular_velocity),
                                 {n, 3});
          const ContactHistory& history = state.contact_history;
          std::vector<std::int64_t> first, second;
          for (const auto& ids : history.ids) {
            first.push_back(ids[0]);
            second.push_back(ids[1]);
          }
          writer.group("/contact_history");
          writer.int64_dataset("/contact_history/id_first", first);
          writer.int64_dataset("/contact_history/id_second", second);
          writer.float64_dataset("/contact_history/tangential_displacement",
                                 flatten(history.tangential_displacement), {history.size(), 3});
        }
        if (!fields.contacts.empty() || !fields.stress.empty()) {
          // The vertices of the particles for viewers (the XDMF sidecar's Polyvertex topology).
          std::vector<std::int64_t> vertex(n);
          std::iota(vertex.begin(), vertex.end(), std::int64_t{0});
          writer.int64_dataset("/particles/vertex", vertex);
        }
        if (!fields.contacts.empty()) writer.int64_dataset("/particles/contacts", fields.contacts);
        if (!fields.stress.empty()) {
          std::vector<double> flat;
          flat.reserve(9 * n);
          for (const Mat3& s : fields.stress)
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b) flat.push_back(s(a, b));
          writer.float64_dataset("/particles/stress", flat, {n, 9});
        }
      });
}

}  // namespace anisogran
