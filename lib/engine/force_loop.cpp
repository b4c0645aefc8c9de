#include "engine/force_loop.hpp"

#include <cmath>
#include <tuple>

#include "engine/effects/background_damping.hpp"
#include "engine/effects/gravity.hpp"
#include "engine/parallel.hpp"
#include "scene/laws/hertz.hpp"
#include "scene/laws/linear_spring_dashpot.hpp"

namespace anisogran {

namespace {

// The normal laws the engine has a pair pass for (the scene parser names the same classes,
// scene/scene.cpp), and the optional body effects; a scene picks one law and any subset of the
// effects. The two passes are instantiated separately, so the count of instantiations is the
// number of laws plus the number of effect subsets, never their product.
template <class... Laws>
struct LawList {};
using NormalLaws = LawList<LinearSpringDashpot, HertzTsuji>;
template <class... Effects>
struct EffectList {};
using BodyEffects = EffectList<effects::BackgroundDamping, effects::Gravity>;

// One list pair (i, j): separation l = x_i - x_j - shift through the stored image, and if the
// spheres overlap the contact law's normal force. Shared by the force pass and the contact
// query, so the law is evaluated in one place.
template <class Law>
struct PairKernel {
  struct Result {
    double branch[3];
    double overlap;
    double normal_force;  // on i along n = l / |l|
    double unit_scale;    // normal_force / |l|: force vector = unit_scale * l
  };

  // Returns false (and leaves result unset) when the spheres do not touch. Law is a final
  // class, so law.force is a direct, inlined call; the masses are loaded only if it uses them.
  static bool evaluate(const Law& law, const double* __restrict x, const double* __restrict v,
                       const double* __restrict radius, const double* __restrict mass,
                       std::size_t i, std::size_t j, const double* __restrict shift,
                       const double rate[3], Result& result) {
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
    result.normal_force = law.force(result.overlap, overlap_rate,
                                    ContactPair{radius[i], radius[j], mass[i], mass[j]});
    result.unit_scale = result.normal_force * inverse_distance;
    return true;
  }
};

// Pass 1: the force of each pair, on its first particle i, summed in list order; the pair's
// force is kept for its partner.
class PairPass {
 public:
  virtual ~PairPass() = default;
  virtual void compute(const ForceInput& input, const std::vector<double>& velocity,
                       ParticleArrays& particles, std::vector<double>& pair_force) const = 0;
  virtual ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const = 0;
  virtual const char* name() const = 0;
};

template <class Law>
class PairPassOf final : public PairPass {
 public:
  explicit PairPassOf(const Law& law) : law_(law) {}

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
    const double* shift = input.image_shift.data();
    const double rate[3] = {input.strain_rate[0], input.strain_rate[1], input.strain_rate[2]};
    const Law law = law_;  // a local copy: its parameters stay in registers

    // Captured by value: the array pointers stay in registers instead of being reloaded from
    // the closure after every store (which the compiler cannot prove they do not alias).
    for_each_particle(n, [=](std::size_t i) {
      double fi[3] = {0.0, 0.0, 0.0};
      for (std::int32_t k = first[i]; k < first[i + 1]; ++k) {
        typename PairKernel<Law>::Result pair;
        const std::size_t p = static_cast<std::size_t>(k);
        if (PairKernel<Law>::evaluate(law, x, v, radius, mass, i,
                                      static_cast<std::size_t>(partner[p]), shift + 3 * image[p],
                                      rate, pair)) {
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
  }

  ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const override {
    const NeighborList& list = input.list;
    const double rate[3] = {input.strain_rate[0], input.strain_rate[1], input.strain_rate[2]};
    ContactList out;
    for (std::size_t i = 0; i < particles.size(); ++i)
      for (std::int32_t k = list.first()[i]; k < list.first()[i + 1]; ++k) {
        const std::size_t p = static_cast<std::size_t>(k);
        const std::size_t j = static_cast<std::size_t>(list.partner()[p]);
        typename PairKernel<Law>::Result pair;
        if (!PairKernel<Law>::evaluate(law_, particles.position.data(), particles.velocity.data(),
                                       particles.radius.data(), particles.mass.data(), i, j,
                                       input.image_shift.data() + 3 * list.image()[p], rate, pair))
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

  const char* name() const override { return law_.name(); }

 private:
  Law law_;
};

// Pass 2: reaction of the pairs naming j as partner, in increasing pair order, then the body
// effects.
class BodyPass {
 public:
  virtual ~BodyPass() = default;
  virtual void compute(const ForceInput& input, const std::vector<double>& velocity,
                       ParticleArrays& particles, const std::vector<double>& pair_force) const = 0;
  virtual std::string names() const = 0;  // " + background_damping + gravity"
};

template <class... Body>
class BodyPassOf final : public BodyPass {
 public:
  explicit BodyPassOf(const Scene& scene) : body_(Body(scene)...) {}

  void compute(const ForceInput& input, const std::vector<double>& velocity,
               ParticleArrays& particles, const std::vector<double>& pair_force) const override {
    const NeighborList& list = input.list;
    const std::int64_t n = static_cast<std::int64_t>(particles.size());
    const double* __restrict v = velocity.data();
    const double* __restrict mass = particles.mass.data();
    double* __restrict f = particles.force.data();
    const double* __restrict fp = pair_force.data();
    const std::int32_t* __restrict partner_first = list.partner_first().data();
    const std::int32_t* __restrict partner_pairs = list.partner_pairs().data();
    for_each_particle(n, [=, this](std::size_t j) {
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

  std::string names() const override {
    std::string out;
    ((out += std::string(" + ") + Body::name), ...);
    return out;
  }

 private:
  std::tuple<Body...> body_;  // only the listed effects hold data
};

class ComposedForceLoop final : public ForceLoop {
 public:
  ComposedForceLoop(std::unique_ptr<PairPass> pair, std::unique_ptr<BodyPass> body)
      : pair_(std::move(pair)), body_(std::move(body)) {
    description_ = pair_->name() + body_->names();
  }

  void compute(const ForceInput& input, const std::vector<double>& velocity,
               ParticleArrays& particles, std::vector<double>& pair_force) const override {
    pair_->compute(input, velocity, particles, pair_force);
    body_->compute(input, velocity, particles, pair_force);
  }
  ContactList contacts(const ForceInput& input, const ParticleArrays& particles) const override {
    return pair_->contacts(input, particles);
  }
  const std::string& description() const override { return description_; }

 private:
  std::unique_ptr<PairPass> pair_;
  std::unique_ptr<BodyPass> body_;
  std::string description_;
};

// The pair pass of the scene's law: the first class of the list that it is.
std::unique_ptr<PairPass> select_law(const NormalLaw& law, LawList<>) {
  throw Error(std::string("force loop: the engine has no pair pass for the contact law '") +
              law.name() + "' (add its class to NormalLaws in engine/force_loop.cpp)");
}
template <class Next, class... Rest>
std::unique_ptr<PairPass> select_law(const NormalLaw& law, LawList<Next, Rest...>) {
  if (const auto* concrete = dynamic_cast<const Next*>(&law))
    return std::make_unique<PairPassOf<Next>>(*concrete);
  return select_law(law, LawList<Rest...>{});
}

// Walks the optional effects, keeping those the scene lists, and instantiates the body pass for
// the chosen set: every subset is compiled here, once.
template <class... Chosen>
std::unique_ptr<BodyPass> select_body(const Scene& scene, EffectList<>) {
  return std::make_unique<BodyPassOf<Chosen...>>(scene);
}
template <class... Chosen, class Next, class... Rest>
std::unique_ptr<BodyPass> select_body(const Scene& scene, EffectList<Next, Rest...>) {
  if (Next::listed(scene)) return select_body<Chosen..., Next>(scene, EffectList<Rest...>{});
  return select_body<Chosen...>(scene, EffectList<Rest...>{});
}

}  // namespace

std::unique_ptr<ForceLoop> make_force_loop(const Scene& scene) {
  if (!scene.normal) throw Error("force loop: the scene '" + scene.name + "' has no normal law");
  return std::make_unique<ComposedForceLoop>(select_law(*scene.normal, NormalLaws{}),
                                             select_body<>(scene, BodyEffects{}));
}

}  // namespace anisogran
