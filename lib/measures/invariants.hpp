// Isotropic and deviatoric parts of a symmetric second-order tensor (section 2.4 of the paper,
// "Isotropic and Deviatoric parts"), used for strain, stress and fabric alike.
#pragma once

#include "core/types.hpp"

namespace anisogran {

// H0 = -E_dot = diag(-1, 1, 0) of the undrained (volume-conserving) biaxial shear path:
// x expands, y compresses, z fixed. With it Fsgn(Q) = sgn(Q_yy - Q_xx).
Mat3 undrained_shear_reference();

// tr(Q)/3: the pressure for Q = sigma (the isotropic fabric F_v is the trace itself, 3x this).
double isotropic_part(const Mat3& q);

// Q^D = Q - (tr(Q)/3) I.
Mat3 deviator(const Mat3& q);

// J2 = (1/2) sum of the squared eigenvalues of Q^D, evaluated as (1/2) Q^D : Q^D (Q symmetric).
double second_deviatoric_invariant(const Mat3& q);

// J3 = det(Q^D) = product of the eigenvalues of Q^D.
double third_deviatoric_invariant(const Mat3& q);

// Fsgn(Q) = sgn(H0 : Q). sgn(0) is taken as +1 so that |Q_dev| = sqrt(2 J2) always holds and the
// magnitude of a deviator orthogonal to H0 is not lost.
double deviatoric_sign(const Mat3& q, const Mat3& reference = undrained_shear_reference());

// The component of the deviator along the path, dev(Q) : H0 / |H0|; equals Q_dev of Eq. (devQ)
// when dev(Q) is parallel to H0 ((Q_yy - Q_xx)/sqrt(2) for the undrained path). Its increment
// is the response along the path even where Q is nearly isotropic and Q_dev's direction random.
double path_component(const Mat3& q, const Mat3& reference = undrained_shear_reference());

// Eq. (devQ): Q_dev = Fsgn(Q) sqrt(2 J2), from the components of the symmetric Q.
double deviatoric_magnitude(const Mat3& q, const Mat3& reference = undrained_shear_reference());

// Eigenvalues of the symmetric Q, ascending. Throws Error if Q has a non-finite component.
Vec3 sorted_eigenvalues(const Mat3& q);

}  // namespace anisogran
