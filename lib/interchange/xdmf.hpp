// XDMF sidecars: a small XML file beside a packing state that points into its HDF5 datasets (no
// data copied), so that ParaView (and VisIt) open the state as particles with radius, mass, id,
// velocity and, where the state stores them, contact count and per-particle stress
// (docs/format.md, "XDMF sidecar").
#pragma once

#include <string>

namespace anisogran {

// The sidecar of a state: its path with the extension replaced by ".xdmf" (a.h5 -> a.xdmf).
std::string sidecar_path(const std::string& state_path);

// The sidecar text for the state file at state_path as seen from a sidecar in folder
// sidecar_folder: reads the state (read_state's checks) and lists every dataset it holds, each
// with the shape it has in the file. Throws Error naming the state on failure.
std::string sidecar_text(const std::string& state_path, const std::string& sidecar_folder);

// Writes sidecar_text atomically to sidecar (refusing to write over the state itself).
void write_sidecar(const std::string& sidecar, const std::string& state_path);

}  // namespace anisogran
