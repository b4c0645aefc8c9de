// Elastic moduli by linear response (section 4.1 of the paper, "Numerical probes"): the
// zero-amplitude limit of the DEM strain probe, computed from the stiffness (Hessian) matrix of
// the contact network instead of by integrating the motion. A homogeneous strain is applied to
// the box and the particles relax non-affinely to the new equilibrium; the change of the
// measured stress per unit strain gives the tangent stiffness, and from it the moduli of
// Eq. (eqnarray:moduli). docs/linear_response.md derives every formula used here.
//
// Conventions (docs/architecture.md): strain and stress are compression positive. A compression
// strain E is the negative of the usual (extension positive) infinitesimal strain e: positions map
// as x -> (I - E) x. Voigt order is (xx, yy, zz, yz, xz, xy); stresses enter with their tensor
// components, strains with engineering shears (2 E_yz, 2 E_xz, 2 E_xy), so that
// delta sigma_voigt = C delta E_voigt.
#pragma once

#include <Eigen/Sparse>
#include <cstdint>
#include <vector>

#include "core/state.hpp"
#include "measures/contact.hpp"
#include "scene/normal_law.hpp"
#include "scene/scene.hpp"

namespace anisogran {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Hessian with respect to the branch vector l of one contact's elastic energy U(delta),
// delta = r_i + r_j - |l|, for any central law: with f(delta) the (repulsive) elastic force,
// k_n = df/d(delta) (NormalLaw::elastic_stiffness) and n = l/|l|,
//   K = k_n n n^T - (f/|l|) (I - n n^T)
// (k_n = k and f = k delta for the paper's Eq. (contactmodel); the effective radius R' enters a
// Hertzian law). The second term is the pre-stress ("geometric") term: a compressed spring
// shortens when its ends move apart sideways, so transverse motion releases energy and lowers
// the stiffness. Throws Error unless the branch is finite and non-zero.
Mat3 contact_stiffness(const Vec3& branch, double overlap, double effective_radius,
                       const NormalLaw& law);

// The part of a contact network that can carry load in the static limit.
struct RigidNetwork {
  std::vector<std::int32_t> particles;  // original index of each kept particle, ascending
  ContactList contacts;                 // kept contacts, i and j renumbered into `particles`
  std::int64_t rattlers_removed = 0;    // particles removed (fewer than 4 contacts, iteratively)
  std::int64_t contacts_removed = 0;    // contacts removed: no overlap, or touching a rattler
};

// Removes contacts with overlap <= 0 (they carry no force and are marginal: they would open
// under extension and close under compression, so no linear response exists for them), then
// removes rattlers, frictionless particles with fewer than 4 contacts, and their contacts,
// repeating until every remaining particle has at least 4 (removing a rattler can make a
// neighbour one). Throws Error if a contact names a particle outside [0, particle_count), joins
// a particle to itself, or has a non-finite overlap.
RigidNetwork rigid_network(std::size_t particle_count, const ContactList& contacts);

// The 3n x 3n Hessian of sum_c U_c with respect to the particle positions (block (i, j) couples
// the displacements of particles i and j), from contact_stiffness of every contact with positive
// overlap; both triangles are stored. radius: one per particle (n = radius.size()). Without
// rattler removal it is singular for a network with rattlers; rigid_network first gives the
// matrix that linear_response factorises.
Eigen::SparseMatrix<double> stiffness_matrix(const std::vector<double>& radius,
                                             const ContactList& contacts, const NormalLaw& law);

// Xi, the right side of the relaxation H u = -Xi: column m holds the forces on the particles
// (3 per particle, as the rows of stiffness_matrix) per unit affine extension e = -E of the Voigt
// compression unit mode m (engineering shears), Xi_i = sum of +-K e l over the contacts of i with
// positive overlap (+ where i is the contact's first particle). radius: one per particle.
Eigen::MatrixXd affine_forces(const std::vector<double>& radius, const ContactList& contacts,
                              const NormalLaw& law);

// The four non-dimensional moduli of Eq. (eqnarray:moduli).
struct ElasticModuli {
  double bulk_modulus = 0;               // B = delta P* / (3 delta eps_v)
  double first_anisotropy_modulus = 0;   // A1 = delta P* / delta eps_dev
  double second_anisotropy_modulus = 0;  // A2 = delta sigma*_dev / (3 delta eps_v)
  double octahedral_shear_modulus = 0;   // G^oct = delta sigma*_dev / delta eps_dev
};

// The moduli that a DEM probe of vanishing amplitude measures on a state of stress `stress`
// (Pa), given its tangent stiffness C (Voigt, compression positive, Pa) and k* (Pa):
//   isotropic probe   E = (3 delta eps_v) I / 3,
//   deviatoric probe  E = delta eps_dev H0 / |H0|, H0 = diag(-1, 1, 0) (the shear path),
// delta P = tr(delta sigma)/3, and delta sigma_dev the change of the magnitude Fsgn sqrt(2 J2)
// of Eq. (devQ): Fsgn(sigma) s : delta sigma / |s| with s the deviator of `stress`; at an
// isotropic state (|s| <= 1e-9 |sigma|) the magnitude of the increment itself, as the probe sees.
// Near isotropy this is the projection of the response onto the (random) direction of the
// residual deviator, not onto the path: see path_projected_moduli.
ElasticModuli elastic_moduli(const Mat6& stiffness, const Mat3& stress, double stiffness_scale);

// The same probes with delta sigma_dev taken as the projection H0 : delta sigma / |H0| of the
// response onto the shear path: linear, independent of the state's deviator, and equal to
// elastic_moduli wherever that deviator is aligned with H0. A probe whose amplitude makes
// |delta s| >> |s| measures it up to the (small) part of the response off the path: the
// meaningful shear modulus of a nearly isotropic state.
ElasticModuli path_projected_moduli(const Mat6& stiffness, double stiffness_scale);

// Where one linear_response call spends its time (wall-clock seconds per stage) and the size of
// its factorisation, for profiling (docs/performance.md, "Linear-response moduli").
struct LinearResponseProfile {
  double network_s = 0;        // rigid_network: overlap filter and rattler removal
  double contacts_s = 0;       // static forces, stress, contact stiffnesses K and Xi
  double assembly_s = 0;       // the lower triangle of the pinned Hessian (triplets, sort)
  double analysis_s = 0;       // fill-reducing ordering and symbolic factorisation
  double factorization_s = 0;  // numeric supernodal factorisation and the pivot check
  double solve_s = 0;          // the six forward and back substitutions
  double response_s = 0;       // the six stress responses and the moduli
  double factor_flops = 0;     // floating-point operations of the numeric factorisation
  double factor_nonzeros = 0;  // non-zeros of the factor L
  double matrix_nonzeros = 0;  // non-zeros of the lower triangle of the pinned Hessian
};

struct LinearResponse {
  // Relaxed moduli (non-affine relaxation included), what the paper's probes measure.
  double bulk_modulus = 0;
  double first_anisotropy_modulus = 0;
  double second_anisotropy_modulus = 0;
  double octahedral_shear_modulus = 0;
  ElasticModuli affine;          // the same, for purely affine particle motion (upper bounds)
  ElasticModuli path_projected;  // relaxed, with delta sigma_dev projected onto the shear path

  Mat6 relaxed_stiffness = Mat6::Zero();  // d sigma / d E after relaxation, Pa
  Mat6 affine_stiffness = Mat6::Zero();   // d sigma / d E with affine motion (Born term), Pa
  Mat3 stress = Mat3::Zero();             // sigma of the rigid network with f = f(delta), Pa
  double stiffness_scale = 0;             // the law's k* (k / (2 <r>) linear), all particles, Pa

  std::int64_t particles_kept = 0;
  std::int64_t rattlers_removed = 0;
  std::int64_t contacts_kept = 0;
  std::int64_t contacts_removed = 0;

  LinearResponseProfile profile;
};

// Linear response of a relaxed packing: contacts of `contacts` (found by the engine on `state`)
// with the elastic part of `law`, any central normal law. Forces are taken as its elastic force
// f(delta) (the static limit: a dashpot carries nothing at rest, so Contact::normal_force is not
// used), stiffnesses as df/d(delta) at each contact's overlap and R'. Non-affine displacements
// solve H u = -Xi on the rigid network, by one supernodal sparse Cholesky factorisation (CHOLMOD)
// of H with one particle pinned, reused for the six strain modes; the three translations, H's
// only zero modes in a stable periodic network, leave u_i - u_j and hence the stress unchanged.
// Every pivot is checked, which certifies that the network is stable. Throws Error if the state
// has no particles or no positive volume, a contact is inconsistent with it, no rigid network
// remains, or the network is floppy or unstable (a pivot <= 1e-10 of the mean contact
// stiffness), i.e. the state is not a relaxed, jammed packing.
LinearResponse linear_response(const PackingState& state, const ContactList& contacts,
                               const NormalLaw& law);
// The same for the scene's laws. A scene with a tangential law is refused (Error): the
// sticking contacts' tangential stiffness and the rotations are not in this Hessian, and the
// frictionless moduli of a frictional packing would be wrong, not approximate.
LinearResponse linear_response(const PackingState& state, const ContactList& contacts,
                               const Scene& scene);

}  // namespace anisogran
