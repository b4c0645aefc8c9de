// LAMMPS files (units si, atom_style sphere) to and from packing states (docs/tools.md, convert).
//   data file: header (box 0..L), Atoms "ID type diameter density x y z # mass m", Velocities
//              "ID vx vy vz wx wy wz"; the title line records step, time and box strain.
//   dump file: "ITEM: ATOMS id type x y z vx vy vz radius mass [omegax omegay omegaz]" frames
//              (read: the last frame).
// Angular velocities go both ways (a frictional state's rotation); a frictional state's contact
// history has no place in either file: read back, such a state has an empty history.
// LAMMPS atom IDs are the state's ids + 1 (LAMMPS IDs start at 1). Numbers are written as the
// shortest text that reads back to the same double, so state -> data -> state is exact: the mass
// comes back from the comment (LAMMPS itself computes it from the density, to round-off).
#pragma once

#include <string>

#include "core/state.hpp"
#include "scene/scene.hpp"

namespace anisogran {

// The LAMMPS input commands of a scene (one per line, after read_data): pair_style granular with
// the normal and tangential sub-models each law gives (lammps_model(); a frictionless scene
// tangential linear_nohistory 0 0), plus fix viscous / fix gravity for its effects. Throws Error
// for a law without a LAMMPS equivalent.
std::string lammps_scene_commands(const Scene& scene);

// Writes atomically; a data file lists the state's scene as LAMMPS commands in header comments.
// Throws Error naming path (e.g. an id LAMMPS cannot take).
void write_lammps_data(const std::string& path, const PackingState& state);
void write_lammps_dump(const std::string& path, const PackingState& state);

// The particles, box, step and time of a LAMMPS file; scene_yaml and provenance are left empty
// for the caller. Throws Error "<path>: line K: <problem>" for anything the format or a packing
// state rules out (a triclinic or non-periodic box, another atom style, a missing column).
PackingState read_lammps_data(const std::string& path);
PackingState read_lammps_dump(const std::string& path);  // the last frame

}  // namespace anisogran
