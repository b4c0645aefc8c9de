#include "packing/gas.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

#include "measures/packing.hpp"
#include "packing/random.hpp"

namespace anisogran {

namespace {

// value as the user typed it: a count as a whole number (1000000000, not 1e+09).
template <typename Value>
void require(bool condition, const std::string& option, Value value, const std::string& expected) {
  if (condition) return;
  std::ostringstream message;
  message << "generate: " << option << " = " << value << " is out of range: expected " << expected;
  throw Error(message.str());
}

// Cells of edge >= largest diameter: a sphere can only overlap spheres in its own
// or the 26 neighbouring cells.
class PlacementGrid {
 public:
  PlacementGrid(double box_length, double largest_diameter, std::size_t particle_count)
      : box_length_(box_length),
        cells_per_axis_(std::max(1, static_cast<int>(std::floor(box_length / largest_diameter)))),
        head_(static_cast<std::size_t>(cells_per_axis_) * cells_per_axis_ * cells_per_axis_, -1),
        next_(particle_count, -1) {}

  int cell_coordinate(double x) const {
    return std::min(cells_per_axis_ - 1, static_cast<int>(x / box_length_ * cells_per_axis_));
  }
  std::size_t cell_index(int cx, int cy, int cz) const {
    auto fold = [this](int c) { return (c % cells_per_axis_ + cells_per_axis_) % cells_per_axis_; };
    return (static_cast<std::size_t>(fold(cx)) * cells_per_axis_ + fold(cy)) * cells_per_axis_ +
           fold(cz);
  }
  void insert(std::size_t particle, const Vec3& position) {
    const std::size_t cell =
        cell_index(cell_coordinate(position.x()), cell_coordinate(position.y()),
                   cell_coordinate(position.z()));
    next_[particle] = head_[cell];
    head_[cell] = static_cast<long>(particle);
  }

  // True if a sphere of the given radius at position overlaps a placed sphere.
  bool overlaps(const Vec3& position, double radius, const PeriodicBox& box,
                const std::vector<Vec3>& positions, const std::vector<double>& radii) const {
    const int cx = cell_coordinate(position.x());
    const int cy = cell_coordinate(position.y());
    const int cz = cell_coordinate(position.z());
    // With fewer than three cells per axis the 27 neighbours repeat; visit each cell once.
    const int reach = cells_per_axis_ >= 3 ? 1 : 0;
    const int span = cells_per_axis_ >= 3 ? 3 : cells_per_axis_;
    for (int ix = 0; ix < span; ++ix)
      for (int iy = 0; iy < span; ++iy)
        for (int iz = 0; iz < span; ++iz) {
          const std::size_t cell =
              reach ? cell_index(cx + ix - 1, cy + iy - 1, cz + iz - 1) : cell_index(ix, iy, iz);
          for (long j = head_[cell]; j >= 0; j = next_[static_cast<std::size_t>(j)]) {
            const auto k = static_cast<std::size_t>(j);
            const double contact = radius + radii[k];
            if (box.minimum_image(position - positions[k]).squaredNorm() < contact * contact)
              return true;
          }
        }
    return false;
  }

 private:
  double box_length_;
  int cells_per_axis_;
  std::vector<long> head_;
  std::vector<long> next_;
};

}  // namespace

double smallest_radius(double mean_radius, double polydispersity) {
  return 2.0 * mean_radius / (1.0 + polydispersity);
}

double largest_radius(double mean_radius, double polydispersity) {
  return polydispersity * smallest_radius(mean_radius, polydispersity);
}

void check_gas_parameters(const GasParameters& p) {
  require(p.particle_count >= 2 && p.particle_count <= 100'000'000, "--n", p.particle_count,
          "2 <= N <= 1e8");
  require(std::isfinite(p.mean_radius) && p.mean_radius > 0, "--radius", p.mean_radius,
          "a mean radius > 0 m");
  require(std::isfinite(p.polydispersity) && p.polydispersity >= 1 && p.polydispersity <= 10, "--w",
          p.polydispersity, "1 <= w = r_max/r_min <= 10");
  require(std::isfinite(p.density) && p.density > 0, "--density", p.density,
          "a density > 0 kg/m^3");
  require(std::isfinite(p.volume_fraction) && p.volume_fraction > 0 && p.volume_fraction < 0.5,
          "--nu", p.volume_fraction, "0 < nu < 0.5 (a gas; compress to go denser)");
  require(std::isfinite(p.velocity_rms) && p.velocity_rms >= 0, "--velocity", p.velocity_rms,
          "a root-mean-square velocity >= 0 m/s");
}

PackingState generate_gas(const GasParameters& p) {
  check_gas_parameters(p);

  RandomStream random(p.seed);
  const std::size_t n = p.particle_count;
  const double r_min = smallest_radius(p.mean_radius, p.polydispersity);
  const double r_max = largest_radius(p.mean_radius, p.polydispersity);

  PackingState state;
  Particles& particles = state.particles;
  particles.resize(n);
  double solid_volume = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    particles.id[i] = static_cast<std::int64_t>(i);
    particles.radius[i] = random.uniform(r_min, r_max);
    particles.mass[i] = p.density * sphere_volume(particles.radius[i]);
    solid_volume += sphere_volume(particles.radius[i]);
  }
  const double length = std::cbrt(solid_volume / p.volume_fraction);
  state.box.lengths = Vec3::Constant(length);
  const double largest_diameter =
      2.0 * *std::max_element(particles.radius.begin(), particles.radius.end());
  if (length <= 2.0 * largest_diameter) {
    std::ostringstream message;
    message
        << "generate: the box for N = " << n << " at nu = " << p.volume_fraction << " has edge "
        << length << " m, not more than twice the largest diameter " << largest_diameter
        << " m, so a sphere could touch two images of another; use more particles or a lower nu";
    throw Error(message.str());
  }

  // Random sequential addition, largest spheres first: they are the hardest to fit.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return particles.radius[a] > particles.radius[b];
  });
  PlacementGrid grid(length, largest_diameter, n);
  std::size_t placed = 0;
  double placed_volume = 0.0;
  for (std::size_t i : order) {
    bool found = false;
    for (std::size_t attempt = 0; attempt < p.max_attempts_per_particle && !found; ++attempt) {
      const Vec3 candidate(random.uniform() * length, random.uniform() * length,
                           random.uniform() * length);
      if (!grid.overlaps(candidate, particles.radius[i], state.box, particles.position,
                         particles.radius)) {
        particles.position[i] = state.box.wrap(candidate);
        grid.insert(i, particles.position[i]);
        found = true;
      }
    }
    if (!found) {
      std::ostringstream message;
      message << "generate: --nu " << p.volume_fraction << " is too high to place " << n
              << " spheres (w = " << p.polydispersity
              << ") without overlap by random sequential addition: stuck after " << placed
              << " spheres at nu = " << placed_volume / state.box.volume() << " ("
              << p.max_attempts_per_particle
              << " rejected positions for one sphere); request a lower nu and compress";
      throw Error(message.str());
    }
    ++placed;
    placed_volume += sphere_volume(particles.radius[i]);
  }

  // Gaussian velocities without net momentum (the box has no walls to absorb it).
  Vec3 momentum = Vec3::Zero();
  double total_mass = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    particles.velocity[i] =
        p.velocity_rms * Vec3(random.normal(), random.normal(), random.normal());
    momentum += particles.mass[i] * particles.velocity[i];
    total_mass += particles.mass[i];
  }
  for (auto& v : particles.velocity) v -= momentum / total_mass;
  return state;
}

}  // namespace anisogran
