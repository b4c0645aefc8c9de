// A body effect a scene can list beside its contact laws (after LAMMPS' fixes: one class per
// effect, which reads its own key and writes its own LAMMPS command): a force on every particle
// that does not come from a contact. Each effect is one final class in scene/effects/, listed once
// in scene/effects/registry.hpp; the force loop instantiates its body pass for the listed subset
// and calls the class's inline add_force, so a scene without an effect pays nothing for it.
#pragma once

#include <string>

namespace anisogran {

class BodyEffect {
 public:
  virtual ~BodyEffect() = default;
  // Its scene key, e.g. "background_damping".
  virtual const char* name() const = 0;
  // Whether it works on the particles from outside (gravity): a held run under it is driven,
  // and the engine's energy criterion of an undriven run does not apply.
  virtual bool drives() const = 0;
  // The spin drag c, kg/s, of a rotating particle: torque -c r^2 w (0: none).
  virtual double spin_drag() const { return 0.0; }
  // Its LAMMPS commands ("fix ...\n" lines; empty where it has no effect).
  virtual std::string lammps_commands() const = 0;
};

}  // namespace anisogran
