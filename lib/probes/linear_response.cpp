#include "probes/linear_response.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#include "measures/invariants.hpp"
#include "measures/packing.hpp"
#include "measures/stress.hpp"
#include "probes/cholmod.hpp"

namespace anisogran {

namespace {

// Seconds since `start`, and `start` moved to now.
double lap(std::chrono::steady_clock::time_point& start) {
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - start).count();
  start = now;
  return seconds;
}

// Frictionless spheres in 3D need at least 4 contacts to be held in place (section 2.1).
constexpr int kMinimumContacts = 4;

// A pivot of the pinned Hessian below this fraction of the mean contact stiffness k_n means a zero
// mode other than the translations: in exact arithmetic the pivot would be 0, so only round-off
// sets its size. Every pivot of a positive definite matrix is at least its smallest eigenvalue,
// which for a jammed network is a small but finite fraction of k_n (of order the overlaps over
// the radii).
constexpr double kFloppyPivot = 1e-10;

// Below this ratio |s| / |sigma| the state counts as isotropic, where the deviatoric magnitude is
// not differentiable; round-off in sigma of a symmetric lattice is far smaller, the deviator of
// any sheared or random packing far larger.
constexpr double kIsotropicDeviator = 1e-9;

// The compression strain tensor of the Voigt unit vector `mode` (engineering shears: the shear
// modes set E_ab = E_ba = 1/2).
Mat3 voigt_strain(int mode) {
  static constexpr std::array<std::array<int, 2>, 6> kAxes{
      {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}};
  const auto [a, b] = kAxes[static_cast<std::size_t>(mode)];
  Mat3 strain = Mat3::Zero();
  const double value = a == b ? 1.0 : 0.5;
  strain(a, b) = value;
  strain(b, a) = value;
  return strain;
}

Eigen::Matrix<double, 6, 1> stress_to_voigt(const Mat3& s) {
  Eigen::Matrix<double, 6, 1> v;
  v << s(0, 0), s(1, 1), s(2, 2), s(1, 2), s(0, 2), s(0, 1);
  return v;
}

Mat3 voigt_to_stress(const Eigen::Matrix<double, 6, 1>& v) {
  Mat3 s;
  s << v(0), v(5), v(4), v(5), v(1), v(3), v(4), v(3), v(2);
  return s;
}

Eigen::Matrix<double, 6, 1> strain_to_voigt(const Mat3& e) {
  Eigen::Matrix<double, 6, 1> v;
  v << e(0, 0), e(1, 1), e(2, 2), 2.0 * e(1, 2), 2.0 * e(0, 2), 2.0 * e(0, 1);
  return v;
}

// Change of the deviatoric magnitude sigma_dev = Fsgn(sigma) |s| (Eq. (devQ)) under the stress
// increment `increment`: its derivative Fsgn(sigma) s : d sigma / |s| (s traceless, so the
// isotropic part of the increment drops out). At an isotropic state the magnitude has a cone
// point; a probe then measures the magnitude of the increment itself, Fsgn(d sigma) |dev d sigma|,
// which is odd in d sigma, so probes of either sign give the same modulus.
double deviatoric_increment(const Mat3& stress, const Mat3& increment) {
  const Mat3 s = deviator(stress);
  const double magnitude = s.norm();
  if (magnitude <= kIsotropicDeviator * stress.norm()) return deviatoric_magnitude(increment);
  return deviatoric_sign(stress) * s.cwiseProduct(increment).sum() / magnitude;
}

// R' of a contact whose particles have the radii `radius`.
double contact_effective_radius(const Contact& contact, const std::vector<double>& radius) {
  return effective_radius(radius[static_cast<std::size_t>(contact.i)],
                          radius[static_cast<std::size_t>(contact.j)]);
}

// K of every contact (contact_stiffness), zero for those without overlap; checks the indices.
std::vector<Mat3> contact_stiffnesses(const std::vector<double>& radius,
                                      const ContactList& contacts, const NormalLaw& law) {
  std::vector<Mat3> stiffness(contacts.size(), Mat3::Zero());
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact& contact = contacts[c];
    check_contact_particles(contact, c, radius.size());
    if (contact.overlap > 0.0)
      stiffness[c] = contact_stiffness(contact.branch, contact.overlap,
                                       contact_effective_radius(contact, radius), law);
  }
  return stiffness;
}

enum class Triangles { both, lower };

// The Hessian of `particle_count` particles from the contacts' stiffnesses K (contact_stiffnesses),
// both triangles or the lower one only. Particles below `first_free` are pinned: their rows and
// columns are left out and the others shift down.
Eigen::SparseMatrix<double> assemble_hessian(std::size_t particle_count,
                                             const ContactList& contacts,
                                             const std::vector<Mat3>& stiffness,
                                             std::size_t first_free, Triangles triangles) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve((triangles == Triangles::both ? 36 : 21) * contacts.size());
  const bool lower_only = triangles == Triangles::lower;
  const auto add_block = [&](std::size_t row_particle, std::size_t col_particle, const Mat3& k) {
    if (row_particle < first_free || col_particle < first_free) return;
    if (lower_only && row_particle < col_particle) return;
    const auto row = static_cast<int>(3 * (row_particle - first_free));
    const auto col = static_cast<int>(3 * (col_particle - first_free));
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (!lower_only || row_particle != col_particle || a >= b)
          triplets.emplace_back(row + a, col + b, k(a, b));
  };
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact& contact = contacts[c];
    if (!(contact.overlap > 0.0)) continue;
    const Mat3& k = stiffness[c];
    const auto i = static_cast<std::size_t>(contact.i), j = static_cast<std::size_t>(contact.j);
    // l = r_i - r_j, so d l / d r_i = I and d l / d r_j = -I.
    add_block(i, i, k);
    add_block(j, j, k);
    add_block(i, j, -k);
    add_block(j, i, -k);
  }
  const auto size = static_cast<int>(3 * (particle_count - first_free));
  Eigen::SparseMatrix<double> hessian(size, size);
  hessian.setFromTriplets(triplets.begin(), triplets.end());  // sums duplicate entries
  return hessian;
}

// Xi of the contacts with positive overlap (affine_forces) from their stiffnesses K.
Eigen::MatrixXd affine_forces_of(std::size_t particle_count, const ContactList& contacts,
                                 const std::vector<Mat3>& stiffness) {
  Eigen::MatrixXd force = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(3 * particle_count), 6);
  for (int m = 0; m < 6; ++m) {
    const Mat3 extension = -voigt_strain(m);
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const Contact& contact = contacts[c];
      if (!(contact.overlap > 0.0)) continue;
      const Vec3 change = stiffness[c] * (extension * contact.branch);
      force.block<3, 1>(3 * contact.i, m) += change;
      force.block<3, 1>(3 * contact.j, m) -= change;
    }
  }
  return force;
}

// The four probes of Eq. (eqnarray:moduli) on the tangent stiffness, with the change of
// sigma_dev under a stress increment given by `deviatoric_change`.
template <typename DeviatoricChange>
ElasticModuli moduli_of_probes(const Mat6& stiffness, double stiffness_scale,
                               const DeviatoricChange& deviatoric_change) {
  if (!(stiffness_scale > 0.0) || !std::isfinite(stiffness_scale))
    throw Error("elastic moduli: stiffness scale k* = " + std::to_string(stiffness_scale) +
                " Pa; expected finite and > 0");
  // Unit probes: 3 delta eps_v = 1 with each axis compressed by 1/3, and delta eps_dev = 1 along
  // the shear path (Fsgn sqrt(2 J2) of H0 / |H0| is 1).
  const Mat3 isotropic_probe = Mat3::Identity() / 3.0;
  const Mat3 deviatoric_probe = undrained_shear_reference() / undrained_shear_reference().norm();
  const Mat3 isotropic_response = voigt_to_stress(stiffness * strain_to_voigt(isotropic_probe));
  const Mat3 deviatoric_response = voigt_to_stress(stiffness * strain_to_voigt(deviatoric_probe));
  // Eq. (eqnarray:moduli)
  ElasticModuli moduli;
  moduli.bulk_modulus = isotropic_part(isotropic_response) / stiffness_scale;
  moduli.first_anisotropy_modulus = isotropic_part(deviatoric_response) / stiffness_scale;
  moduli.second_anisotropy_modulus = deviatoric_change(isotropic_response) / stiffness_scale;
  moduli.octahedral_shear_modulus = deviatoric_change(deviatoric_response) / stiffness_scale;
  return moduli;
}

// The pivots of the supernodal LL^T factor, the squares of L's diagonal, in its (fill-reducing)
// order. Each supernode stores its columns as one dense column-major block of its rows, the
// diagonal block on top.
Eigen::VectorXd supernodal_pivots(const cholmod_factor& factor) {
  Eigen::VectorXd pivots(static_cast<Eigen::Index>(factor.n));
  const auto* super = static_cast<const int*>(factor.super);
  const auto* rows = static_cast<const int*>(factor.pi);
  const auto* start = static_cast<const int*>(factor.px);
  const auto* values = static_cast<const double*>(factor.x);
  for (std::size_t s = 0; s < factor.nsuper; ++s) {
    const int height = rows[s + 1] - rows[s];
    for (int k = super[s]; k < super[s + 1]; ++k) {
      const int local = k - super[s];
      const double diagonal = values[start[s] + local * (height + 1)];
      pivots(k) = diagonal * diagonal;
    }
  }
  return pivots;
}

// Non-affine displacements u (one column per strain mode) solving H u = -Xi, by one supernodal
// Cholesky factorisation LL^T of H with particle 0 pinned (CHOLMOD), reused for every mode (Xi
// sums to zero, so the translation removed by pinning changes no u_i - u_j). A pivot below
// kFloppyPivot of the mean contact stiffness, or a non-positive one, is a zero or unstable mode
// beyond the translations: Error.
Eigen::MatrixXd solve_pinned(std::size_t n, const ContactList& contacts,
                             const std::vector<Mat3>& stiffness, double mean_stiffness,
                             const Eigen::MatrixXd& affine_force, LinearResponseProfile& profile) {
  Eigen::MatrixXd displacement = Eigen::MatrixXd::Zero(affine_force.rows(), affine_force.cols());
  if (n < 2) return displacement;
  auto clock = std::chrono::steady_clock::now();
  Eigen::SparseMatrix<double> pinned =
      assemble_hessian(n, contacts, stiffness, 1, Triangles::lower);
  pinned.makeCompressed();
  profile.assembly_s = lap(clock);
  profile.matrix_nonzeros = static_cast<double>(pinned.nonZeros());
  cholmod_sparse matrix = cholmod_lower_view(pinned, CHOLMOD_REAL);

  Cholmod cholmod;
  cholmod_common& common = cholmod.common();
  // METIS nested dissection alone: CHOLMOD's default tries AMD first and keeps the better, but on
  // a 3D contact network AMD's factor costs 2.6 times METIS's flops (docs/performance.md), so the
  // trial is wasted. Where CHOLMOD was built without METIS, its default.
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_METIS;
  cholmod.factor() = cholmod_analyze(&matrix, &common);
  if (cholmod.factor() == nullptr && common.status == CHOLMOD_NOT_INSTALLED) {
    common.nmethods = 0;
    common.status = CHOLMOD_OK;
    cholmod.factor() = cholmod_analyze(&matrix, &common);
  }
  profile.analysis_s = lap(clock);
  profile.factor_flops = common.fl;
  profile.factor_nonzeros = common.lnz;
  if (cholmod.factor() != nullptr) cholmod_factorize(&matrix, cholmod.factor(), &common);
  const double threshold = kFloppyPivot * mean_stiffness;
  const auto describe = [&] {
    std::ostringstream network;
    network << "linear response: the stiffness matrix of the rigid network (" << n << " particles, "
            << contacts.size() << " contacts)";
    return network.str();
  };
  if (cholmod.factor() == nullptr || (common.status < 0))
    throw Error(describe() + ": CHOLMOD failed (status " + std::to_string(common.status) + ")");
  const cholmod_factor& factor = *cholmod.factor();
  const Eigen::VectorXd pivots = supernodal_pivots(factor);
  // A non-positive pivot stops the factorisation at column `minor`; the pivots from there on
  // are not computed.
  const bool indefinite = common.status == CHOLMOD_NOT_POSDEF || factor.minor < factor.n;
  const Eigen::Index computed =
      indefinite ? static_cast<Eigen::Index>(factor.minor) : pivots.size();
  const auto soft = (pivots.head(computed).array() <= threshold).count();
  if (indefinite || soft > 0) {
    std::ostringstream message;
    message << describe() << " has ";
    if (indefinite)
      message << "a non-positive pivot at column " << factor.minor << " of the factorisation";
    else
      message << soft << " pivot(s) below " << threshold << " N/m (smallest " << pivots.minCoeff()
              << ")";
    message << ": beyond the 3 translations the network has floppy or unstable modes, so the "
               "state is not a relaxed, jammed packing";
    throw Error(message.str());
  }
  profile.factorization_s = lap(clock);

  const auto free = static_cast<Eigen::Index>(3 * n - 3);
  Eigen::MatrixXd rhs = -affine_force.bottomRows(free);
  cholmod_dense right{};
  right.nrow = static_cast<std::size_t>(free);
  right.ncol = static_cast<std::size_t>(rhs.cols());
  right.nzmax = right.nrow * right.ncol;
  right.d = right.nrow;
  right.x = rhs.data();
  right.xtype = CHOLMOD_REAL;
  right.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* solution = cholmod_solve(CHOLMOD_A, cholmod.factor(), &right, &common);
  if (solution == nullptr)
    throw Error(describe() + ": CHOLMOD's solve failed (status " + std::to_string(common.status) +
                ")");
  displacement.bottomRows(free) =
      Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(solution->x), free, rhs.cols());
  cholmod_free_dense(&solution, &common);
  profile.solve_s = lap(clock);
  return displacement;
}
}  // namespace

Mat3 contact_stiffness(const Vec3& branch, double overlap, double effective_radius,
                       const NormalLaw& law) {
  const double length = branch.norm();
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(overlap)) {
    std::ostringstream message;
    message << "contact stiffness: branch (" << branch.transpose() << ") m with overlap " << overlap
            << " m; expected a finite, non-zero branch and a finite overlap";
    throw Error(message.str());
  }
  const Vec3 n = branch / length;
  const Mat3 normal = n * n.transpose();
  const double force = law.elastic_force(overlap, effective_radius);  // at rest: no dashpot
  return law.elastic_stiffness(overlap, effective_radius) * normal -
         (force / length) * (Mat3::Identity() - normal);
}

RigidNetwork rigid_network(std::size_t particle_count, const ContactList& contacts) {
  std::vector<bool> active(contacts.size(), false);
  std::vector<std::vector<std::size_t>> incident(particle_count);
  std::vector<int> count(particle_count, 0);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact& contact = contacts[c];
    check_contact_particles(contact, c, particle_count);
    if (!std::isfinite(contact.overlap))
      throw Error("rigid network: contact " + std::to_string(c) + " has overlap " +
                  std::to_string(contact.overlap) + " m; expected a finite value");
    if (!(contact.overlap > 0.0)) continue;
    active[c] = true;
    for (const std::int32_t p : {contact.i, contact.j}) {
      incident[static_cast<std::size_t>(p)].push_back(c);
      ++count[static_cast<std::size_t>(p)];
    }
  }

  // Removing a rattler lowers its neighbours' counts; the stack holds the particles found below
  // the threshold and not yet removed, so each particle is removed once.
  std::vector<bool> kept(particle_count, true);
  std::vector<std::size_t> pending;
  for (std::size_t p = 0; p < particle_count; ++p)
    if (count[p] < kMinimumContacts) {
      kept[p] = false;
      pending.push_back(p);
    }
  while (!pending.empty()) {
    const std::size_t p = pending.back();
    pending.pop_back();
    for (const std::size_t c : incident[p]) {
      if (!active[c]) continue;
      active[c] = false;
      const auto other = static_cast<std::size_t>(
          contacts[c].i == static_cast<std::int32_t>(p) ? contacts[c].j : contacts[c].i);
      if (kept[other] && --count[other] < kMinimumContacts) {
        kept[other] = false;
        pending.push_back(other);
      }
    }
  }

  RigidNetwork network;
  std::vector<std::int32_t> renumbered(particle_count, -1);
  for (std::size_t p = 0; p < particle_count; ++p)
    if (kept[p]) {
      renumbered[p] = static_cast<std::int32_t>(network.particles.size());
      network.particles.push_back(static_cast<std::int32_t>(p));
    }
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (!active[c]) continue;
    Contact contact = contacts[c];
    contact.i = renumbered[static_cast<std::size_t>(contact.i)];
    contact.j = renumbered[static_cast<std::size_t>(contact.j)];
    network.contacts.push_back(contact);
  }
  network.rattlers_removed = static_cast<std::int64_t>(particle_count) -
                             static_cast<std::int64_t>(network.particles.size());
  network.contacts_removed = static_cast<std::int64_t>(contacts.size()) -
                             static_cast<std::int64_t>(network.contacts.size());
  return network;
}

Eigen::MatrixXd affine_forces(const std::vector<double>& radius, const ContactList& contacts,
                              const NormalLaw& law) {
  return affine_forces_of(radius.size(), contacts, contact_stiffnesses(radius, contacts, law));
}

Eigen::SparseMatrix<double> stiffness_matrix(const std::vector<double>& radius,
                                             const ContactList& contacts, const NormalLaw& law) {
  return assemble_hessian(radius.size(), contacts, contact_stiffnesses(radius, contacts, law), 0,
                          Triangles::both);
}

ElasticModuli elastic_moduli(const Mat6& stiffness, const Mat3& stress, double stiffness_scale) {
  return moduli_of_probes(stiffness, stiffness_scale, [&](const Mat3& increment) {
    return deviatoric_increment(stress, increment);
  });
}

ElasticModuli path_projected_moduli(const Mat6& stiffness, double stiffness_scale) {
  const Mat3 path = undrained_shear_reference() / undrained_shear_reference().norm();
  return moduli_of_probes(stiffness, stiffness_scale, [&](const Mat3& increment) {
    return path.cwiseProduct(increment).sum();
  });
}

LinearResponse linear_response(const PackingState& state, const ContactList& contacts,
                               const NormalLaw& law) {
  const std::size_t particle_count = state.particles.size();
  const double volume = state.box.volume();
  if (!(volume > 0.0) || !std::isfinite(volume))
    throw Error("linear response: box volume " + std::to_string(volume) +
                " m^3; expected finite and > 0");

  LinearResponse response;
  LinearResponseProfile& profile = response.profile;
  auto clock = std::chrono::steady_clock::now();
  response.stiffness_scale = stiffness_scale(law, mean_radius(state.particles));
  RigidNetwork network = rigid_network(particle_count, contacts);
  profile.network_s = lap(clock);
  const std::size_t n = network.particles.size();
  if (n == 0)
    throw Error("linear response: no rigid contact network: all " + std::to_string(particle_count) +
                " particles are rattlers (fewer than " + std::to_string(kMinimumContacts) +
                " contacts), so the state is not jammed");
  response.particles_kept = static_cast<std::int64_t>(n);
  response.rattlers_removed = network.rattlers_removed;
  response.contacts_kept = static_cast<std::int64_t>(network.contacts.size());
  response.contacts_removed = network.contacts_removed;

  std::vector<double> radius(n);  // of the kept particles, in the network's numbering
  for (std::size_t p = 0; p < n; ++p)
    radius[p] = state.particles.radius[static_cast<std::size_t>(network.particles[p])];

  // The static forces f(delta) of the kept contacts, in the measures' stress definition.
  for (Contact& contact : network.contacts)
    contact.normal_force =
        law.elastic_force(contact.overlap, contact_effective_radius(contact, radius));
  response.stress = contact_stress(network.contacts, volume);

  // Every kept contact has a positive overlap.
  const std::vector<Mat3> stiffness = contact_stiffnesses(radius, network.contacts, law);
  double mean_stiffness = 0;
  for (const Contact& contact : network.contacts)
    mean_stiffness +=
        law.elastic_stiffness(contact.overlap, contact_effective_radius(contact, radius));
  mean_stiffness /= static_cast<double>(std::max<std::size_t>(network.contacts.size(), 1));

  const Eigen::MatrixXd affine_force = affine_forces_of(n, network.contacts, stiffness);
  std::array<Mat3, 6> extension;
  for (int m = 0; m < 6; ++m) extension[static_cast<std::size_t>(m)] = -voigt_strain(m);
  profile.contacts_s = lap(clock);
  // Non-affine displacements: the forces stay balanced, H u + Xi = 0.
  const Eigen::MatrixXd displacement =
      solve_pinned(n, network.contacts, stiffness, mean_stiffness, affine_force, profile);
  clock = std::chrono::steady_clock::now();

  // delta sigma = -tr(e) sigma + (1/V) sum_c [dl (x) f n - l (x) K dl], the change of
  // (1/V) sum_c l (x) f(l) n(l) under dl with d(f n)/dl = -K and dV/V = tr e.
  for (int m = 0; m < 6; ++m) {
    const Mat3& e = extension[static_cast<std::size_t>(m)];
    Mat3 affine = -e.trace() * response.stress;
    Mat3 relaxed = affine;
    for (std::size_t c = 0; c < network.contacts.size(); ++c) {
      const Contact& contact = network.contacts[c];
      const Vec3& l = contact.branch;
      const Vec3 force = (contact.normal_force / l.norm()) * l;
      const Vec3 affine_change = e * l;
      const Vec3 relaxed_change = affine_change + displacement.block<3, 1>(3 * contact.i, m) -
                                  displacement.block<3, 1>(3 * contact.j, m);
      affine +=
          (affine_change * force.transpose() - l * (stiffness[c] * affine_change).transpose()) /
          volume;
      relaxed +=
          (relaxed_change * force.transpose() - l * (stiffness[c] * relaxed_change).transpose()) /
          volume;
    }
    // Exactly symmetric for central forces; averaging removes the round-off asymmetry.
    response.affine_stiffness.col(m) = stress_to_voigt(0.5 * (affine + affine.transpose()));
    response.relaxed_stiffness.col(m) = stress_to_voigt(0.5 * (relaxed + relaxed.transpose()));
  }

  response.affine =
      elastic_moduli(response.affine_stiffness, response.stress, response.stiffness_scale);
  const ElasticModuli relaxed =
      elastic_moduli(response.relaxed_stiffness, response.stress, response.stiffness_scale);
  response.bulk_modulus = relaxed.bulk_modulus;
  response.first_anisotropy_modulus = relaxed.first_anisotropy_modulus;
  response.second_anisotropy_modulus = relaxed.second_anisotropy_modulus;
  response.octahedral_shear_modulus = relaxed.octahedral_shear_modulus;
  response.path_projected =
      path_projected_moduli(response.relaxed_stiffness, response.stiffness_scale);
  profile.response_s = lap(clock);
  return response;
}

LinearResponse linear_response(const PackingState& state, const ContactList& contacts,
                               const Scene& scene) {
  if (scene.tangential)
    throw Error("linear response: the scene '" + scene.name + "' has the tangential law '" +
                scene.tangential->name() +
                "', and the linear response has the normal contact stiffness only (no sticking "
                "tangential stiffness, no rotations): it is not computed for a frictional scene; "
                "use the DEM strain probes (probe --no-linear-response)");
  return linear_response(state, contacts, *scene.normal);
}

}  // namespace anisogran
