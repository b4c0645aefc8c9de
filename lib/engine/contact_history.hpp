// The contact history of a tangential law across neighbour-list rebuilds, particle reorders and
// files (docs/contact_laws.md, "History lifecycle"). In the engine the history is an array per
// list pair (PairArrays::tangential_displacement, xi of the pair's particle i relative to its
// partner); between lists and in files it is keyed by the pair's particle ids (ContactHistory,
// core/state.hpp), which neither a rebuild nor a reorder changes.
#pragma once

#include <vector>

#include "core/state.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particle_arrays.hpp"

namespace anisogran {

// The pairs of `list` with a non-zero stretch (the touching ones: a pair that stops touching
// loses its history in the force loop), keyed by ids, first id < second, sorted.
ContactHistory keyed_history(const NeighborList& list, const ParticleArrays& particles,
                             const std::vector<double>& tangential_displacement);

// The stretch of every pair of `list` (3 per pair, oriented as the list's pair), taken from
// `history` where it names the pair and zero otherwise (a new contact). Pairs of `history` that
// the list does not hold are dropped: they are no longer within the list's reach, so not touching.
std::vector<double> listed_history(const ContactHistory& history, const NeighborList& list,
                                   const ParticleArrays& particles);

}  // namespace anisogran
