// In-memory packing state: the content of a packing-state file (docs/format.md).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/box.hpp"
#include "core/types.hpp"

namespace anisogran {

struct Particles {
  std::vector<std::int64_t> id;
  std::vector<double> radius;  // m
  std::vector<double> mass;    // kg
  std::vector<Vec3> position;  // m, wrapped into the box
  std::vector<Vec3> velocity;  // m/s
  // rad/s, only in a state of a scene with a tangential law (format version 2); empty otherwise.
  std::vector<Vec3> angular_velocity;

  std::size_t size() const { return radius.size(); }
  void resize(std::size_t n) {
    id.resize(n);
    radius.resize(n);
    mass.resize(n);
    position.resize(n);
    velocity.resize(n);
  }
};

// Root attributes describing where a file came from (see core/provenance.hpp).
struct Provenance {
  std::string tool;
  std::string tool_version;
  std::string command_line;
  std::string created;                               // UTC, ISO 8601
  std::map<std::string, std::string> parent_sha256;  // input path -> SHA-256 hex
  // The accuracy and cost of the run that wrote the file (attributes of /run, docs/format.md):
  // what the tool measured of its own result (e.g. relax_kinetic_ratio). wall_time_s, the
  // seconds from the tool's start to the write, is added by the writer.
  std::map<std::string, double> run_record;
};

// The history of the touching pairs of a frictional state (/contact_history, format version 2):
// for each pair, its two particle ids (first < second) and the tangential spring's stretch xi of
// the first's contact point relative to the second's, m. Sorted by the id pair. Keyed by ids, so
// it does not depend on the order of particles in a file or in the engine.
struct ContactHistory {
  std::vector<std::array<std::int64_t, 2>> ids;
  std::vector<Vec3> tangential_displacement;  // m

  std::size_t size() const { return ids.size(); }
};

struct PackingState {
  PeriodicBox box;
  Particles particles;
  std::string scene_yaml;  // the scene, verbatim, so that a state is self-describing
  std::int64_t step = 0;
  double time = 0.0;      // s
  Provenance provenance;  // filled on read; set by write_state's caller through make_provenance
  // Frictional states only (particles.angular_velocity not empty): the contacts' history.
  ContactHistory contact_history;
};

// Per-particle quantities derived from the contacts, stored beside a state for viewers
// (/particles/contacts and /particles/stress, docs/format.md). Readers never take them from a
// file: they follow from the state and are recomputed by whoever writes one.
struct ParticleFields {
  std::vector<std::int64_t> contacts;  // contacts of each particle
  std::vector<Mat3> stress;            // Pa, per-particle stress (measures/stress.hpp)
};

}  // namespace anisogran
