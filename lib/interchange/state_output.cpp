#include "interchange/state_output.hpp"

#include "core/state_io.hpp"
#include "engine/contacts.hpp"
#include "interchange/xdmf.hpp"
#include "measures/coordination.hpp"
#include "measures/stress.hpp"
#include "scene/scene.hpp"

namespace anisogran {

ParticleFields particle_fields(const PackingState& state) {
  const Scene scene = parse_scene(state.scene_yaml, "the state's scene");
  const ContactList contacts = find_contacts(state, scene);
  ParticleFields fields;
  for (const auto count : contacts_per_particle(state.particles.size(), contacts))
    fields.contacts.push_back(count);
  fields.stress = particle_stress(contacts, state.particles.radius);
  return fields;
}

void write_state_and_sidecar(const std::string& path, const PackingState& state) {
  PackingState wrapped = state;  // as write_state stores it, checked before contacts are sought
  for (Vec3& position : wrapped.particles.position) position = wrapped.box.wrap(position);
  check_state_values(wrapped, path + ": refusing to write");
  const ParticleFields fields = [&] {
    try {
      return particle_fields(wrapped);
    } catch (const Error& e) {
      throw Error(path + ": refusing to write: " + e.what());
    }
  }();
  write_state(path, state, fields);
  write_sidecar(sidecar_path(path), path);
}

}  // namespace anisogran
