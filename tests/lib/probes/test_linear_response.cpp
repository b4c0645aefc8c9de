// Linear-response moduli (lib/probes/linear_response): the contact Hessian against finite
// differences, an FCC crystal against closed forms, and a disordered jammed packing (made here by
// FIRE minimisation and Newton polishing) against the spectrum of its stiffness matrix, the
// affine bounds, and finite strains applied and relaxed to equilibrium.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "measures/invariants.hpp"
#include "measures/stress.hpp"
#include "probes/linear_response.hpp"
#include "scene/laws/hertz_tsuji.hpp"
#include "scene/laws/linear_spring_dashpot.hpp"

namespace anisogran {
namespace {

// Every pair closer than the sum of its radii (minimum image), by brute force.
ContactList find_contacts(const PackingState& state, const LinearSpringDashpot& law) {
  ContactList contacts;
  const Particles& p = state.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Vec3 branch = state.box.minimum_image(p.position[i] - p.position[j]);
      const double overlap = p.radius[i] + p.radius[j] - branch.norm();
      if (overlap <= 0.0) continue;
      contacts.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), branch,
                          overlap, law.stiffness * overlap});
    }
  return contacts;
}

PackingState make_state(const Vec3& lengths, const std::vector<Vec3>& positions,
                        const std::vector<double>& radii) {
  PackingState state;
  state.box.lengths = lengths;
  state.particles.resize(positions.size());
  for (std::size_t p = 0; p < positions.size(); ++p) {
    state.particles.id[p] = static_cast<std::int64_t>(p);
    state.particles.radius[p] = radii[p];
    state.particles.mass[p] = 1.0;
    state.particles.position[p] = state.box.wrap(positions[p]);
    state.particles.velocity[p] = Vec3::Zero();
  }
  return state;
}

// cells^3 cubic cells of side a, four sites each (FCC) or one (simple cubic).
PackingState cubic_lattice(int cells, double a, double radius, bool face_centred) {
  const std::vector<Vec3> fcc_basis{{0, 0, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 0.5, 0}};
  const std::vector<Vec3> sc_basis{{0, 0, 0}};
  const std::vector<Vec3>& basis = face_centred ? fcc_basis : sc_basis;
  std::vector<Vec3> positions;
  for (int x = 0; x < cells; ++x)
    for (int y = 0; y < cells; ++y)
      for (int z = 0; z < cells; ++z)
        for (const Vec3& b : basis) positions.push_back(a * (Vec3(x, y, z) + b));
  return make_state(Vec3::Constant(cells * a), positions,
                    std::vector<double>(positions.size(), radius));
}

// The elastic energy of one spring, U = (k/2) (R - |l|)^2, with R fixed.
double pair_energy(const Vec3& branch, double contact_distance, double k) {
  const double overlap = contact_distance - branch.norm();
  return 0.5 * k * overlap * overlap;
}

TEST(ContactStiffness, IsTheHessianOfThePairEnergy) {
  const LinearSpringDashpot law{2.5e7, 1.0};
  const Vec3 branch(1.1e-3, -0.4e-3, 0.7e-3);
  const double overlap = 3e-5;
  const double contact_distance = branch.norm() + overlap;
  const Mat3 k = contact_stiffness(branch, overlap, /*effective_radius (unused)=*/0.5e-3, law);
  // Central differences of the analytic gradient dU/dl = -k (R - |l|) n.
  const auto gradient = [&](const Vec3& l) {
    return Vec3(-law.stiffness * (contact_distance - l.norm()) * l.normalized());
  };
  const double h = 1e-7 * branch.norm();
  Mat3 numeric;
  for (int b = 0; b < 3; ++b) {
    const Vec3 step = h * Vec3::Unit(b);
    numeric.col(b) = (gradient(branch + step) - gradient(branch - step)) / (2 * h);
  }
  EXPECT_LT((numeric - k).norm(), 1e-7 * k.norm());
  EXPECT_LT((k - k.transpose()).norm(), 1e-15 * k.norm());

  // The sign of the pre-stress term from the energy alone: a transverse move p of the compressed
  // spring lowers its energy, U(l + t p) - U(l) = -(f / 2|l|) t^2 + O(t^4).
  const Vec3 n = branch.normalized();
  const Vec3 p = n.cross(Vec3::UnitZ()).normalized();
  const double t = 1e-3 * branch.norm();
  const double second_difference = (pair_energy(branch + t * p, contact_distance, law.stiffness) -
                                    2 * pair_energy(branch, contact_distance, law.stiffness) +
                                    pair_energy(branch - t * p, contact_distance, law.stiffness)) /
                                   (t * t);
  const double expected = -law.stiffness * overlap / branch.norm();
  EXPECT_LT(second_difference, 0.0);
  EXPECT_NEAR(second_difference, expected, 1e-4 * std::abs(expected));
  EXPECT_NEAR(p.dot(k * p), expected, 1e-12 * law.stiffness);
  EXPECT_NEAR(n.dot(k * n), law.stiffness, 1e-12 * law.stiffness);

  EXPECT_THROW(contact_stiffness(Vec3::Zero(), overlap, 0.5e-3, law), Error);
}

// For Hertz's law the Hessian is that of U(delta) = (2/5) k_n delta^(5/2), k_n = (4/3) E* sqrt(R'),
// with df/d(delta) = (3/2) k_n delta^(1/2) along n and -f/|l| across: second differences of the
// energy itself.
TEST(ContactStiffness, IsTheHessianOfTheHertzPairEnergy) {
  const HertzTsuji law(1.36e12, 0.2, 0.9, 1.0);
  const Vec3 branch(1.1e-3, -0.4e-3, 0.7e-3);
  const double overlap = 3e-5, radius = 0.4e-3;  // R'
  const double contact_distance = branch.norm() + overlap;
  const Mat3 k = contact_stiffness(branch, overlap, radius, law);
  const auto energy = [&](const Vec3& l) {
    return 0.4 * 4.0 / 3.0 * law.effective_modulus() * std::sqrt(radius) *
           std::pow(contact_distance - l.norm(), 2.5);
  };
  const double h = 1e-4 * overlap;
  Mat3 numeric;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const Vec3 da = h * Vec3::Unit(a), db = h * Vec3::Unit(b);
      numeric(a, b) = (energy(branch + da + db) - energy(branch + da - db) -
                       energy(branch - da + db) + energy(branch - da - db)) /
                      (4 * h * h);
    }
  EXPECT_LT((numeric - k).norm(), 1e-5 * k.norm());
  const Vec3 n = branch.normalized();
  EXPECT_NEAR(n.dot(k * n), law.elastic_stiffness(overlap, radius), 1e-12 * k.norm());
}

TEST(RigidNetwork, RemovesRattlersUntilEveryParticleHasFourContacts) {
  // Particles 0-4 all joined to each other (4 contacts each); particle 5 joins 0, 1, 2 and 6;
  // particle 6 touches only 5. Removing 6 leaves 5 with 3 contacts, so 5 goes too. Particle 7
  // has no contact; the extra contact 3-4 has no overlap and is dropped first.
  ContactList contacts;
  const auto join = [&](int i, int j, double overlap) {
    contacts.push_back({i, j, Vec3(1.0, 0.0, 0.0), overlap, overlap});
  };
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) join(i, j, 0.01);
  for (const int i : {0, 1, 2, 6}) join(5, i, 0.01);
  join(3, 4, 0.0);
  const RigidNetwork network = rigid_network(8, contacts);
  EXPECT_EQ(network.particles, (std::vector<std::int32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(network.rattlers_removed, 3);
  EXPECT_EQ(network.contacts.size(), 10u);
  EXPECT_EQ(network.contacts_removed, 5);
  for (const Contact& c : network.contacts) {
    EXPECT_LT(c.i, 5);
    EXPECT_LT(c.j, 5);
  }

  contacts.push_back({2, 9, Vec3(1.0, 0.0, 0.0), 0.01, 0.01});
  EXPECT_THROW(rigid_network(8, contacts), Error);
}

// FCC of equal spheres, nearest neighbours at d = a / sqrt(2) compressed by delta. Every
// particle is a centre of inversion, so the affine motion leaves every force balanced (Xi = 0)
// and the relaxed response equals the affine one. Summing the affine response over the 6
// contacts per particle, <110> directions, with N/V = 4/a^3 and f = k delta:
//   sigma = (2N/V) f d I,
//   C11 = (N/V)(k d^2 - f d), C12 = (N/V)(k d^2/2 + 5 f d/2), C44 = (N/V)(k d^2 - 3 f d)/2,
//   B k* = (C11 + 2 C12)/3 = (2N/V)(k d^2 + 2 f d)/3,
//   G^oct k* = C11 - C12 = (N/V)(k d^2 - 7 f d)/2  (sigma_dev of diag(-1,1,0)/sqrt(2) strain),
//   A1 = A2 = 0 (cubic symmetry: no pressure from the deviatoric probe, and no deviator from
//   the isotropic one).
struct Fcc {
  double radius = 1e-3;
  double overlap = 2e-5;
  double distance = 2 * radius - overlap;
  double a = std::numbers::sqrt2 * distance;
  LinearSpringDashpot law{1e8, 1.0};
  double k = law.stiffness;
  double f = k * overlap;
  double density = 4.0 / (a * a * a);  // N/V
  double kstar = k / (2 * radius);
};

TEST(LinearResponse, FccCrystalMatchesClosedForms) {
  const Fcc fcc;
  const PackingState state = cubic_lattice(4, fcc.a, fcc.radius, true);
  const ContactList contacts = find_contacts(state, fcc.law);
  ASSERT_EQ(contacts.size(), 6 * state.particles.size());
  const LinearResponse r = linear_response(state, contacts, fcc.law);
  EXPECT_EQ(r.particles_kept, 256);
  EXPECT_EQ(r.rattlers_removed, 0);
  EXPECT_EQ(r.contacts_kept, 6 * 256);

  const double d = fcc.distance, k = fcc.k, f = fcc.f, nv = fcc.density;
  const double pressure = 2 * nv * f * d;
  EXPECT_LT((r.stress - pressure * Mat3::Identity()).norm(), 1e-12 * pressure);
  EXPECT_NEAR(r.stiffness_scale, fcc.kstar, 1e-12 * fcc.kstar);

  const double c11 = nv * (k * d * d - f * d);
  const double c12 = nv * (k * d * d / 2 + 2.5 * f * d);
  const double c44 = nv * (k * d * d - 3 * f * d) / 2;
  Mat6 expected = Mat6::Zero();
  expected.topLeftCorner<3, 3>().setConstant(c12);
  expected.topLeftCorner<3, 3>().diagonal().setConstant(c11);
  expected.bottomRightCorner<3, 3>().diagonal().setConstant(c44);
  EXPECT_LT((r.affine_stiffness - expected).norm(), 1e-10 * c11);
  EXPECT_LT((r.relaxed_stiffness - expected).norm(), 1e-10 * c11);

  const double bulk = 2 * nv * (k * d * d + 2 * f * d) / 3 / fcc.kstar;
  const double shear = nv * (k * d * d - 7 * f * d) / 2 / fcc.kstar;
  // At this isotropic state the response to the path's strain lies along the path itself, so the
  // path projection and the magnitude of the increment agree.
  for (const ElasticModuli& m :
       {r.affine, r.path_projected,
        ElasticModuli{r.bulk_modulus, r.first_anisotropy_modulus, r.second_anisotropy_modulus,
                      r.octahedral_shear_modulus}}) {
    EXPECT_NEAR(m.bulk_modulus, bulk, 1e-10 * bulk);
    EXPECT_NEAR(m.octahedral_shear_modulus, shear, 1e-10 * bulk);
    EXPECT_NEAR(m.first_anisotropy_modulus, 0.0, 1e-10 * bulk);
    EXPECT_NEAR(m.second_anisotropy_modulus, 0.0, 1e-10 * bulk);
  }
}

TEST(LinearResponse, RattlerInAnOctahedralHoleChangesNothing) {
  // A small sphere in the octahedral hole at the cube centre (a/2, a/2, a/2), shifted towards
  // the +x face centre so that it touches that neighbour only: one contact, a rattler.
  const Fcc fcc;
  PackingState state = cubic_lattice(4, fcc.a, fcc.radius, true);
  const ContactList crystal = find_contacts(state, fcc.law);
  const LinearResponse reference = linear_response(state, crystal, fcc.law);

  state.particles.resize(state.particles.size() + 1);
  const std::size_t rattler = state.particles.size() - 1;
  state.particles.radius[rattler] = 0.2 * fcc.distance;
  state.particles.position[rattler] = Vec3::Constant(fcc.a / 2) + Vec3(0.02 * fcc.distance, 0, 0);
  const ContactList contacts = find_contacts(state, fcc.law);
  ASSERT_EQ(contacts.size(), crystal.size() + 1);
  const LinearResponse r = linear_response(state, contacts, fcc.law);
  EXPECT_EQ(r.rattlers_removed, 1);
  EXPECT_EQ(r.contacts_removed, 1);
  EXPECT_LT((r.relaxed_stiffness - reference.relaxed_stiffness).norm(),
            1e-14 * reference.relaxed_stiffness.norm());
  EXPECT_LT((r.stress - reference.stress).norm(), 1e-14 * reference.stress.norm());
}

TEST(LinearResponse, RejectsUnjammedAndUnstableNetworks) {
  const Fcc fcc;
  // Spheres that do not touch: no rigid network.
  const PackingState loose = cubic_lattice(3, fcc.a, 0.3 * fcc.a, true);
  EXPECT_THROW(linear_response(loose, find_contacts(loose, fcc.law), fcc.law), Error);
  // A compressed simple cubic lattice has 6 contacts per particle, yet its rows slide sideways
  // and the pre-stress makes that motion unstable: the pinned Hessian is indefinite.
  const PackingState cubic = cubic_lattice(4, fcc.distance, fcc.radius, false);
  const ContactList contacts = find_contacts(cubic, fcc.law);
  ASSERT_EQ(contacts.size(), 3 * cubic.particles.size());
  EXPECT_THROW(linear_response(cubic, contacts, fcc.law), Error);
  EXPECT_THROW(elastic_moduli(Mat6::Identity(), Mat3::Identity(), 0.0), Error);
}

// A fixed contact network under the homogeneous deformation x -> (I + e) x (e extension
// positive): l_c = (I + e) l0_c + u_i - u_j, which holds across the periodic boundaries too,
// since the images move with the box.
struct Network {
  std::size_t particles = 0;
  std::vector<std::array<std::int32_t, 2>> pairs;
  std::vector<Vec3> branch;              // l0
  std::vector<double> contact_distance;  // r_i + r_j
  std::vector<double> radius;            // of each particle
  double volume = 0;
  LinearSpringDashpot law{1.0, 0.0};

  ContactList contacts(const Mat3& e, const Eigen::VectorXd& u) const {
    ContactList list;
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      const auto [i, j] = pairs[c];
      const Vec3 l = (Mat3::Identity() + e) * branch[c] + u.segment<3>(3 * i) - u.segment<3>(3 * j);
      const double overlap = contact_distance[c] - l.norm();
      list.push_back({i, j, l, overlap, law.stiffness * overlap});
    }
    return list;
  }

  Eigen::VectorXd forces(const ContactList& list) const {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * particles));
    for (const Contact& c : list) {
      const Vec3 force = c.normal_force * c.branch.normalized();
      f.segment<3>(3 * c.i) += force;
      f.segment<3>(3 * c.j) -= force;
    }
    return f;
  }

  // Newton iterations on the harmonic energy with particle 0 held: quadratic convergence to the
  // equilibrium of the strained network.
  Eigen::VectorXd relax(const Mat3& e, Eigen::VectorXd u) const {
    const auto free = static_cast<Eigen::Index>(3 * particles - 3);
    for (int iteration = 0; iteration < 8; ++iteration) {
      const ContactList list = contacts(e, u);
      const Eigen::SparseMatrix<double> h = stiffness_matrix(radius, list, law);
      const Eigen::SparseMatrix<double> pinned = h.bottomRightCorner(free, free);
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(pinned);
      u.tail(free) += factor.solve(forces(list).tail(free));
    }
    return u;
  }

  Mat3 stress(const Mat3& e, const Eigen::VectorXd& u) const {
    return contact_stress(contacts(e, u), volume * (Mat3::Identity() + e).determinant());
  }
};

// A disordered jammed packing: radii uniform in [0.6, 1.4] (k = 1, <r> ~ 1), random positions
// at volume fraction 0.70, FIRE minimisation of the harmonic energy, then Newton polishing of
// the rigid network until the residual forces are at round-off. The rattlers stay where FIRE
// left them, with whatever small overlaps they have.
struct JammedPacking {
  PackingState state;
  ContactList contacts;  // of every particle, rattlers included
  Network network;       // the rigid network, renumbered
};

JammedPacking make_jammed_packing() {
  constexpr std::size_t n = 150;
  const LinearSpringDashpot law{1.0, 0.0};
  std::mt19937_64 random(20140611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> radii(n);
  double solid = 0;
  for (double& r : radii) {
    r = 0.6 + 0.8 * unit(random);
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  const double side = std::cbrt(solid / 0.70);
  std::vector<Vec3> x(n);
  for (Vec3& p : x) p = side * Vec3(unit(random), unit(random), unit(random));
  PackingState state = make_state(Vec3::Constant(side), x, radii);

  // FIRE (Bitzek et al. 2006) with unit masses and a Verlet list rebuilt after moves of half the
  // skin.
  const double skin = 0.3;
  std::vector<std::array<std::size_t, 2>> candidates;
  std::vector<Vec3> at_build;
  const auto rebuild = [&] {
    candidates.clear();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (state.box.minimum_image(x[i] - x[j]).norm() < radii[i] + radii[j] + skin)
          candidates.push_back({i, j});
    at_build = x;
  };
  const auto force = [&](std::vector<Vec3>& f) {
    std::fill(f.begin(), f.end(), Vec3::Zero());
    for (const auto [i, j] : candidates) {
      const Vec3 l = state.box.minimum_image(x[i] - x[j]);
      const double overlap = radii[i] + radii[j] - l.norm();
      if (overlap <= 0) continue;
      const Vec3 fi = law.stiffness * overlap * l.normalized();
      f[i] += fi;
      f[j] -= fi;
    }
  };
  rebuild();
  std::vector<Vec3> v(n, Vec3::Zero()), f(n);
  double dt = 0.05, alpha = 0.1;
  int since_negative = 0;
  force(f);
  for (int step = 0; step < 200000; ++step) {
    double largest = 0;
    for (const Vec3& fi : f) largest = std::max(largest, fi.norm());
    if (largest < 1e-9) break;
    double power = 0, vnorm = 0, fnorm = 0;
    for (std::size_t p = 0; p < n; ++p) {
      power += f[p].dot(v[p]);
      vnorm += v[p].squaredNorm();
      fnorm += f[p].squaredNorm();
    }
    vnorm = std::sqrt(vnorm);
    fnorm = std::sqrt(fnorm);
    if (power > 0) {
      for (std::size_t p = 0; p < n; ++p) v[p] = (1 - alpha) * v[p] + alpha * vnorm / fnorm * f[p];
      if (++since_negative > 5) {
        dt = std::min(1.1 * dt, 0.5);
        alpha *= 0.99;
      }
    } else {
      for (Vec3& vp : v) vp.setZero();
      dt *= 0.5;
      alpha = 0.1;
      since_negative = 0;
    }
    // Semi-implicit Euler, the usual FIRE integrator.
    double moved = 0;
    for (std::size_t p = 0; p < n; ++p) {
      v[p] += dt * f[p];
      x[p] += dt * v[p];
      moved = std::max(moved, (x[p] - at_build[p]).norm());
    }
    if (moved > skin / 2) rebuild();
    force(f);
  }
  state = make_state(Vec3::Constant(side), x, radii);

  JammedPacking packing;
  const RigidNetwork rigid = rigid_network(n, find_contacts(state, law));
  Network& net = packing.network;
  net.particles = rigid.particles.size();
  net.volume = state.box.volume();
  for (const std::int32_t p : rigid.particles) net.radius.push_back(radii[p]);
  for (const Contact& c : rigid.contacts) {
    net.pairs.push_back({c.i, c.j});
    net.branch.push_back(c.branch);
    net.contact_distance.push_back(radii[rigid.particles[c.i]] + radii[rigid.particles[c.j]]);
  }
  const Eigen::VectorXd u =
      net.relax(Mat3::Zero(), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * net.particles)));
  for (std::size_t p = 0; p < net.particles; ++p) x[rigid.particles[p]] += u.segment<3>(3 * p);
  for (std::size_t c = 0; c < net.branch.size(); ++c)
    net.branch[c] += u.segment<3>(3 * net.pairs[c][0]) - u.segment<3>(3 * net.pairs[c][1]);
  packing.state = make_state(Vec3::Constant(side), x, radii);
  packing.contacts = find_contacts(packing.state, law);
  return packing;
}

const JammedPacking& jammed_packing() {
  static const JammedPacking packing = make_jammed_packing();
  return packing;
}

TEST(JammedPacking, IsBalancedAndHasRattlers) {
  const JammedPacking& packing = jammed_packing();
  const Network& net = packing.network;
  const ContactList list = net.contacts(
      Mat3::Zero(), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * net.particles)));
  EXPECT_LT(net.forces(list).cwiseAbs().maxCoeff(), 1e-13);
  for (const Contact& c : list) EXPECT_GT(c.overlap, 0.0);
  // The polished positions give the same rigid network, and FIRE left some rattlers.
  const RigidNetwork rigid = rigid_network(packing.state.particles.size(), packing.contacts);
  EXPECT_EQ(rigid.particles.size(), net.particles);
  EXPECT_EQ(rigid.contacts.size(), net.pairs.size());
  EXPECT_GT(rigid.rattlers_removed, 0);
}

TEST(StiffnessMatrix, IsSymmetricPositiveSemidefiniteWithOnlyTheTranslationsAsZeroModes) {
  const JammedPacking& packing = jammed_packing();
  const RigidNetwork rigid = rigid_network(packing.state.particles.size(), packing.contacts);
  const LinearSpringDashpot law{1.0, 0.0};
  std::vector<double> rigid_radius;
  for (const std::int32_t p : rigid.particles)
    rigid_radius.push_back(packing.state.particles.radius[p]);
  const Eigen::MatrixXd h = Eigen::MatrixXd(stiffness_matrix(rigid_radius, rigid.contacts, law));
  EXPECT_LT((h - h.transpose()).norm(), 1e-15 * h.norm());
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues();
  for (int z = 0; z < 3; ++z) EXPECT_LT(std::abs(eigenvalues(z)), 1e-12);
  EXPECT_GT(eigenvalues(3), 1e-6);  // the softest vibration, well above round-off
  // The translations are exact zero modes: the rows of each column block sum to zero.
  for (int a = 0; a < 3; ++a) {
    Eigen::VectorXd translation = Eigen::VectorXd::Zero(h.rows());
    for (Eigen::Index p = 0; p < h.rows() / 3; ++p) translation(3 * p + a) = 1.0;
    EXPECT_LT((h * translation).norm(), 1e-13);
  }

  // Without rattler removal the same contacts leave the rattlers' modes at zero (or below).
  const Eigen::MatrixXd full =
      Eigen::MatrixXd(stiffness_matrix(packing.state.particles.radius, packing.contacts, law));
  const Eigen::VectorXd all = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(full).eigenvalues();
  EXPECT_LT(all(3), 1e-6);
}

TEST(LinearResponse, RelaxationSoftensTheAffineResponse) {
  const JammedPacking& packing = jammed_packing();
  const LinearSpringDashpot law{1.0, 0.0};
  const LinearResponse r = linear_response(packing.state, packing.contacts, law);
  EXPECT_EQ(static_cast<std::size_t>(r.particles_kept), packing.network.particles);
  EXPECT_GT(r.rattlers_removed, 0);
  EXPECT_GT(r.bulk_modulus, 0.0);
  EXPECT_GT(r.octahedral_shear_modulus, 0.0);
  EXPECT_LT(r.bulk_modulus, r.affine.bulk_modulus);
  EXPECT_LT(r.octahedral_shear_modulus, r.affine.octahedral_shear_modulus);
  // C_affine - C_relaxed = (1/V) Xi^T H^+ Xi (in Voigt pairing): symmetric, positive semidefinite.
  const Mat6 softening = r.affine_stiffness - r.relaxed_stiffness;
  EXPECT_LT((softening - softening.transpose()).norm(), 1e-10 * softening.norm());
  const Eigen::Matrix<double, 6, 1> eigenvalues =
      Eigen::SelfAdjointEigenSolver<Mat6>(0.5 * (softening + softening.transpose())).eigenvalues();
  EXPECT_GT(eigenvalues.minCoeff(), -1e-10 * softening.norm());
}

// The sparse supernodal Cholesky against a dense solve of the same equations:
// C_affine - C_relaxed = Xi^T H^+ Xi / V (docs/linear_response.md, "Stress response"), with H^+ Xi
// from a dense LDL^T of the stiffness_matrix with particle 0 pinned (the former direct solver,
// written densely). Tangent and moduli agree to round-off.
TEST(LinearResponse, MatchesADenseSolveOfTheSameEquations) {
  const JammedPacking& packing = jammed_packing();
  const LinearSpringDashpot law{1.0, 0.0};
  const LinearResponse r = linear_response(packing.state, packing.contacts, law);
  const RigidNetwork rigid = rigid_network(packing.state.particles.size(), packing.contacts);
  std::vector<double> radius;
  for (const std::int32_t p : rigid.particles) radius.push_back(packing.state.particles.radius[p]);
  const Eigen::MatrixXd xi = affine_forces(radius, rigid.contacts, law);
  const auto size = static_cast<Eigen::Index>(3 * radius.size());
  const Eigen::MatrixXd h = Eigen::MatrixXd(stiffness_matrix(radius, rigid.contacts, law));
  const Eigen::Index free = size - 3;  // particle 0 pinned
  const Eigen::MatrixXd u = h.bottomRightCorner(free, free).ldlt().solve(xi.bottomRows(free));
  const Mat6 softening = xi.bottomRows(free).transpose() * u / packing.state.box.volume();
  const Mat6 dense = r.affine_stiffness - softening;
  EXPECT_LT((dense - r.relaxed_stiffness).norm(), 1e-10 * softening.norm());
  const ElasticModuli moduli = elastic_moduli(dense, r.stress, r.stiffness_scale);
  const ElasticModuli path = path_projected_moduli(dense, r.stiffness_scale);
  const double tolerance = 1e-10 * r.bulk_modulus;
  EXPECT_NEAR(r.bulk_modulus, moduli.bulk_modulus, tolerance);
  EXPECT_NEAR(r.first_anisotropy_modulus, moduli.first_anisotropy_modulus, tolerance);
  EXPECT_NEAR(r.second_anisotropy_modulus, moduli.second_anisotropy_modulus, tolerance);
  EXPECT_NEAR(r.octahedral_shear_modulus, moduli.octahedral_shear_modulus, tolerance);
  EXPECT_NEAR(r.path_projected.second_anisotropy_modulus, path.second_anisotropy_modulus,
              tolerance);
  EXPECT_NEAR(r.path_projected.octahedral_shear_modulus, path.octahedral_shear_modulus, tolerance);
}

// The stiffness against finite strains: apply E = +-h E_m (compression) to the box and the
// particles, relax to equilibrium by Newton iterations, measure sigma, and difference.
TEST(LinearResponse, MatchesRelaxedFiniteStrains) {
  const JammedPacking& packing = jammed_packing();
  const Network& net = packing.network;
  const LinearResponse r = linear_response(packing.state, packing.contacts, net.law);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * net.particles));
  const double h = 1e-6;
  const double scale = r.relaxed_stiffness.norm();
  for (int m = 0; m < 6; ++m) {
    Eigen::Matrix<double, 6, 1> unit = Eigen::Matrix<double, 6, 1>::Zero();
    unit(m) = 1.0;
    Mat3 compression;  // E of the Voigt unit vector (engineering shears)
    compression << unit(0), unit(5) / 2, unit(4) / 2, unit(5) / 2, unit(1), unit(3) / 2,
        unit(4) / 2, unit(3) / 2, unit(2);
    const Mat3 plus = -h * compression, minus = h * compression;  // extension e = -E
    const Mat3 affine = (net.stress(plus, zero) - net.stress(minus, zero)) / (2 * h);
    const Mat3 relaxed =
        (net.stress(plus, net.relax(plus, zero)) - net.stress(minus, net.relax(minus, zero))) /
        (2 * h);
    const auto voigt = [](const Mat3& s) {
      Eigen::Matrix<double, 6, 1> v;
      v << s(0, 0), s(1, 1), s(2, 2), s(1, 2), s(0, 2), s(0, 1);
      return v;
    };
    EXPECT_LT((voigt(affine) - r.affine_stiffness.col(m)).norm(), 1e-6 * scale) << "mode " << m;
    EXPECT_LT((voigt(relaxed) - r.relaxed_stiffness.col(m)).norm(), 1e-6 * scale) << "mode " << m;
  }

  // The moduli as a DEM probe measures them: finite differences of P* and sigma*_dev (Eq. (devQ)
  // with Fsgn) after isotropic (3 d eps_v = h) and deviatoric (d eps_dev = h) probes.
  const double kstar = r.stiffness_scale;
  const Mat3 iso = Mat3::Identity() / 3.0;
  const Mat3 dev = undrained_shear_reference() / std::numbers::sqrt2;
  const auto probe = [&](const Mat3& direction) {
    const Mat3 sigma_plus = net.stress(-h * direction, net.relax(-h * direction, zero));
    const Mat3 sigma_minus = net.stress(h * direction, net.relax(h * direction, zero));
    return std::array<double, 3>{
        (isotropic_part(sigma_plus) - isotropic_part(sigma_minus)) / (2 * h * kstar),
        (deviatoric_magnitude(sigma_plus) - deviatoric_magnitude(sigma_minus)) / (2 * h * kstar),
        dev.cwiseProduct(sigma_plus - sigma_minus).sum() / (2 * h * kstar)};
  };
  const auto [bulk, second_anisotropy, second_along_path] = probe(iso);
  const auto [first_anisotropy, shear, shear_along_path] = probe(dev);
  const double tolerance = 1e-6 * r.bulk_modulus;
  EXPECT_NEAR(r.bulk_modulus, bulk, tolerance);
  EXPECT_NEAR(r.first_anisotropy_modulus, first_anisotropy, tolerance);
  EXPECT_NEAR(r.second_anisotropy_modulus, second_anisotropy, tolerance);
  EXPECT_NEAR(r.octahedral_shear_modulus, shear, tolerance);
  EXPECT_NEAR(r.path_projected.bulk_modulus, bulk, tolerance);
  EXPECT_NEAR(r.path_projected.first_anisotropy_modulus, first_anisotropy, tolerance);
  EXPECT_NEAR(r.path_projected.second_anisotropy_modulus, second_along_path, tolerance);
  EXPECT_NEAR(r.path_projected.octahedral_shear_modulus, shear_along_path, tolerance);
  // The packing is not exactly isotropic, so the anisotropy moduli are small but not zero.
  EXPECT_GT(std::abs(deviatoric_magnitude(r.stress)), 1e-6 * isotropic_part(r.stress));
}

}  // namespace
}  // namespace anisogran
