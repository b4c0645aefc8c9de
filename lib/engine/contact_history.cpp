#include "engine/contact_history.hpp"

#include <algorithm>
#include <numeric>

namespace anisogran {

namespace {

using Key = std::array<std::int64_t, 2>;

// The key of list pair (i, j) and the sign that turns i's stretch into the first id's.
Key key_of(std::int64_t id_i, std::int64_t id_j, double& sign) {
  sign = id_i < id_j ? 1.0 : -1.0;
  return id_i < id_j ? Key{id_i, id_j} : Key{id_j, id_i};
}

}  // namespace

ContactHistory keyed_history(const NeighborList& list, const ParticleArrays& particles,
                             const std::vector<double>& displacement) {
  std::vector<Key> keys;
  std::vector<Vec3> stretch;
  for (std::size_t i = 0; i + 1 < list.first().size(); ++i)
    for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k) {
      const std::size_t p = static_cast<std::size_t>(k);
      const Vec3 xi(displacement[3 * p], displacement[3 * p + 1], displacement[3 * p + 2]);
      if (xi == Vec3::Zero()) continue;
      double sign;
      keys.push_back(
          key_of(particles.id[i], particles.id[static_cast<std::size_t>(list.partner()[p])], sign));
      stretch.push_back(sign * xi);
    }
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  ContactHistory out;
  out.ids.reserve(keys.size());
  out.tangential_displacement.reserve(keys.size());
  for (const std::size_t c : order) {
    out.ids.push_back(keys[c]);
    out.tangential_displacement.push_back(stretch[c]);
  }
  return out;
}

std::vector<double> listed_history(const ContactHistory& history, const NeighborList& list,
                                   const ParticleArrays& particles) {
  std::vector<double> out(3 * list.pair_count(), 0.0);
  if (history.size() == 0) return out;
  for (std::size_t i = 0; i + 1 < list.first().size(); ++i)
    for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k) {
      const std::size_t p = static_cast<std::size_t>(k);
      double sign;
      const Key key =
          key_of(particles.id[i], particles.id[static_cast<std::size_t>(list.partner()[p])], sign);
      const auto found = std::lower_bound(history.ids.begin(), history.ids.end(), key);
      if (found == history.ids.end() || *found != key) continue;
      const Vec3& xi =
          history.tangential_displacement[static_cast<std::size_t>(found - history.ids.begin())];
      for (int a = 0; a < 3; ++a) out[3 * p + a] = sign * xi[a];
    }
  return out;
}

}  // namespace anisogran
