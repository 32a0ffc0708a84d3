#pragma once
/// Rotation matrices (active: p' = R p) and their conversion to and from quaternions.
#include "types.hpp"

namespace rotkit {

/// R(q) for a unit Hamilton quaternion (active). Precondition: |q| = 1.
Mat3 matrix_from_quat(const Quat& q);

/// Unit quaternion of a rotation matrix by the largest-pivot method (Shepperd 1978; Markley
/// 2008): the largest of 1 + tr R, 1 + 2 r_ii - tr R picks the component computed by a square
/// root, so no division by a small number happens, also at 180 degrees where w = 0 (the source
/// text's formula divides by q0 there). Returns the quaternion whose matrix_from_quat is R (not
/// its conjugate). Precondition: R orthonormal with det +1; result not canonicalized.
Quat quat_from_matrix(const Mat3& R);

/// max |(R^T R - I)_ij|: how far R is from orthonormal.
double orthonormality_error(const Mat3& R);

/// Nearest rotation in the Frobenius norm, U V^T of the SVD R = U S V^T (Markley 2008).
/// Precondition: det R > 0.
Mat3 nearest_rotation(const Mat3& R);

}  // namespace rotkit
