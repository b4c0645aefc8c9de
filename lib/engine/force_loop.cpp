#include "engine/force_loop.hpp"

#include <cmath>
#include <tuple>
#include <type_traits>

#include "engine/effects/background_damping.hpp"
#include "engine/effects/gravity.hpp"
#include "engine/effects/linear_spring_dashpot.hpp"
#include "engine/parallel.hpp"

namespace anisogran {

namespace {

// The optional body effects the registry knows; a scene enables any subset.
template <class... Effects>
struct EffectList {};
using BodyEffects = EffectList<effects::BackgroundDamping, effects::Gravity>;

// One list pair (i, j): separation l = x_i - x_j - shift through the stored image, and if the
// spheres overlap the contact law's normal force. Shared by the force pass and the contact
// query, so Eq. (contactmodel) is evaluated in one place.
template <class NormalLaw>
struct PairKernel {
  struct Result {
    double branch[3];
    double overlap;
    double normal_force;  // on i along n = l / |l|
    double unit_scale;    // normal_force / |l|: force vector = unit_scale * l
  };

  // Returns false (and leaves result unset) when the spheres do not touch.
  static bool evaluate(const NormalLaw& law, const double* __restrict x, const double* __restrict v,
                       const double* __restrict radius, std::size_t i, std::size_t j,
                       const double* __restrict shift, const double rate[3], Result& result) {
    const double lx = x[3 * i] - x[3 * j] - shift[0];
    const double ly = x[3 * i + 1] - x[3 * j + 1] - shift[1];
    const double lz = x[3 * i + 2] - x[3 * j + 2] - shift[2];
    const double contact_distance = radius[i] + radius[j];
    const double distance2 = lx * lx + ly * ly + lz * lz;
    if (distance2 >= contact_distance * contact_distance) return false;  // before any sqrt
    const double distance = std::sqrt(distance2);
    const double inverse_distance = 1.0 / distance;
    // Relative velocity of i with respect to j: peculiar part plus the affine streaming of the
    // box, u(x_i) - u(x_j) = -rate o l (the same for every periodic image).
    const double gx = v[3 * i] - v[3 * j] - rate[0] * lx;
    const double gy = v[3 * i + 1] - v[3 * j + 1] - rate[1] * ly;
    const double gz = v[3 * i + 2] - v[3 * j + 2] - rate[2] * lz;
    const double overlap_rate = -(gx * lx + gy * ly + gz * lz) * inverse_distance;
    result.branch[0] = lx;
    result.branch[1] = ly;
    result.branch[2] = lz;
    result.overlap = contact_distance - distance;
    result.normal_force = law.normal_force(result.overlap, overlap_rate);
    result.unit_scale = result.normal_force * inverse_distance;
    return true;
  }
};

template <class NormalLaw, class... Body>
class ForceLoopOf final : public ForceLoop {
 public:
  explicit ForceLoopOf(const Scene& scene) : law_(scene), body_(Body(scene)...) {
    description_ = NormalLaw::name;
    ((description_ += std::string(" + ") + Body::name), ...);
  }

  void compute(const ForceInput& input, const std::vector<double>& velocity,
               ParticleArrays& particles, std::vector<double>& pair_force) const override {
    const NeighborList& list = input.list;
    const std::int64_t n = static_cast<std::int64_t>(particles.size());
    pair_force.resize(3 * list.pair_count());
    const double* __restrict x = particles.position.data();
    const double* __restrict v = velocity.data();
    const double* __restrict radius = particles.radius.data();
    const double* __restrict mass = particles.mass.data();
    double* __restrict f = particles.force.data();
    double* __restrict fp = pair_force.data();
    const std::int32_t* __restrict first = list.first().data();
    const std::int32_t* __restrict partner = list.partner().data();
    const std::uint8_t* __restrict image = list.image().data();
    const std::int32_t* __restrict partner_first = list.partner_first().data();
    const std::int32_t* __restrict partner_pairs = list.partner_pairs().data();
    const double* shift = input.image_shift.data();
    const double rate[3] = {input.strain_rate[0], input.strain_rate[1], input.strain_rate[2]};
    const NormalLaw law = law_;

    // Pass 1: the force of each pair, on its first particle i, summed in list order; the pair's
    // force is kept for its partner.
    for_each_particle(n, [&](std::size_t i) {
      double fi[3] = {0.0, 0.0, 0.0};
      for (std::int32_t k = first[i]; k < first[i + 1]; ++k) {
        typename PairKernel<NormalLaw>::Result pair;
        const std::size_t p = static_cast<std::size_t>(k);
        if (PairKernel<NormalLaw>::evaluate(law, x, v, radius, i,
                                            static_cast<std::size_t>(partner[p]),
                                            shift + 3 * image[p], rate, pair)) {
          for (int a = 0; a < 3; ++a) {
            const double component = pair.unit_scale * pair.branch[a];
            fp[3 * p + a] = component;
            fi[a] += component;
          }
        } else {
          for (int a = 0; a < 3; ++a) fp[3 * p + a] = 0.0;
        }
      }
      for (int a = 0; a < 3; ++a) f[3 * i + a] = fi[a];
    });
    // Pass 2: reaction of the pairs naming j as partner, in increasing pair order, then the body
    // effects.
    for_each_particle(n, [&](std::size_t j) {
      double reaction[3] = {0.0, 0.0, 0.0};
      for (std::int32_t k = partner_first[j]; k < partner_first[j + 1]; ++k) {
        const std::size_t p = static_cast<std::size_t>(partner_pairs[k]);
        for (int a = 0; a < 3; ++a) reaction[a] += fp[3 * p + a];
      }
      double* fj = f + 3 * j;
      for (int a = 0; a < 3; ++a) fj[a] -= reaction[a];
      std::apply([&](const Body&... effect) { (effect.add_force(mass[j], v + 3 * j, fj), ...); },
                 body_);
    });
  }

  ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const override {
    const NeighborList& list = input.list;
    const double rate[3] = {input.strain_rate[0], input.strain_rate[1], input.strain_rate[2]};
    ContactList out;
    for (std::size_t i = 0; i < particles.size(); ++i)
      for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k) {
        const std::size_t p = static_cast<std::size_t>(k);
        const std::size_t j = static_cast<std::size_t>(list.partner()[p]);
        typename PairKernel<NormalLaw>::Result pair;
        if (!PairKernel<NormalLaw>::evaluate(
                law_, particles.position.data(), particles.velocity.data(), particles.radius.data(),
                i, j, input.image_shift.data() + 3 * list.image()[p], rate, pair))
          continue;
        Contact contact;
        contact.i = static_cast<std::int32_t>(i);
        contact.j = static_cast<std::int32_t>(j);
        contact.branch = Vec3(pair.branch[0], pair.branch[1], pair.branch[2]);
        contact.overlap = pair.overlap;
        contact.normal_force = pair.normal_force;
        out.push_back(contact);
      }
    return out;
  }

  const std::string& description() const override { return description_; }

 private:
  NormalLaw law_;
  std::tuple<Body...> body_;  // only the listed effects hold data
  std::string description_;
};

// Walks the optional effects, keeping those the scene lists, and instantiates the loop for the
// chosen set: every subset is compiled here, once.
template <class... Chosen>
std::unique_ptr<ForceLoop> select(const Scene& scene, EffectList<>) {
  return std::make_unique<ForceLoopOf<effects::LinearSpringDashpotForce, Chosen...>>(scene);
}
template <class... Chosen, class Next, class... Rest>
std::unique_ptr<ForceLoop> select(const Scene& scene, EffectList<Next, Rest...>) {
  if (Next::listed(scene)) return select<Chosen..., Next>(scene, EffectList<Rest...>{});
  return select<Chosen...>(scene, EffectList<Rest...>{});
}

}  // namespace

std::unique_ptr<ForceLoop> make_force_loop(const Scene& scene) {
  return select<>(scene, BodyEffects{});
}

}  // namespace anisogran
