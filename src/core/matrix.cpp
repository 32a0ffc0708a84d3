#include "matrix.hpp"

#include <cmath>

#include <Eigen/SVD>

namespace rotkit {

Mat3 matrix_from_quat(const Quat& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double xx = x * x, yy = y * y, zz = z * z, ww = w * w;
  const double xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
  Mat3 R;
  R << ww + xx - yy - zz, 2 * (xy - wz), 2 * (xz + wy),  //
      2 * (xy + wz), ww - xx + yy - zz, 2 * (yz - wx),   //
      2 * (xz - wy), 2 * (yz + wx), ww - xx - yy + zz;
  return R;
}

Quat quat_from_matrix(const Mat3& R) {
  const double tr = R.trace();
  // Candidates 4 w^2, 4 x^2, 4 y^2, 4 z^2 (each = 1 + ... for an exact rotation).
  const double c[4] = {1 + tr, 1 + 2 * R(0, 0) - tr, 1 + 2 * R(1, 1) - tr, 1 + 2 * R(2, 2) - tr};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (c[i] > c[k]) k = i;
  const double s = 2.0 * std::sqrt(c[k]);  // = 4 |component k|
  double w, x, y, z;
  switch (k) {
    case 0:
      w = 0.25 * s;
      x = (R(2, 1) - R(1, 2)) / s;
      y = (R(0, 2) - R(2, 0)) / s;
      z = (R(1, 0) - R(0, 1)) / s;
      break;
    case 1:
      x = 0.25 * s;
      w = (R(2, 1) - R(1, 2)) / s;
      y = (R(0, 1) + R(1, 0)) / s;
      z = (R(0, 2) + R(2, 0)) / s;
      break;
    case 2:
      y = 0.25 * s;
      w = (R(0, 2) - R(2, 0)) / s;
      x = (R(0, 1) + R(1, 0)) / s;
      z = (R(1, 2) + R(2, 1)) / s;
      break;
    default:
      z = 0.25 * s;
      w = (R(1, 0) - R(0, 1)) / s;
      x = (R(0, 2) + R(2, 0)) / s;
      y = (R(1, 2) + R(2, 1)) / s;
      break;
  }
  Quat q(w, x, y, z);
  q.normalize();
  return q;
}

double orthonormality_error(const Mat3& R) {
  return (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
}

Mat3 nearest_rotation(const Mat3& R) {
  Eigen::JacobiSVD<Mat3> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 U = svd.matrixU();
  const Mat3 V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0) U.col(2) *= -1;
  return U * V.transpose();
}

}  // namespace rotkit
