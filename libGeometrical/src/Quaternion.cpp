#include "GranOO/Geometrical/Quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace Geom {

Quaternion::Quaternion(const Vector& axis, double angle) : frame_(&axis.GetFrame()) {
  GRANOO_REQUIRE(!axis.IsNull(), "the rotation axis must not be the null vector");
  const Eigen::Vector3d u = axis.GetEigen() / axis.GetNorm();
  const double s = std::sin(0.5 * angle);
  // Thesis eq A.20: Q = (cos(θ/2), p sin(θ/2)).
  q_ = Eigen::Quaterniond(std::cos(0.5 * angle), s * u.x(), s * u.y(), s * u.z());
}

Quaternion Quaternion::Inverse() const {
  RequireNonZero();
  // Thesis eq A.8.
  return Quaternion(Eigen::Quaterniond(q_.conjugate().coeffs() / q_.squaredNorm()), *frame_);
}

double Quaternion::GetAngle() const {
  // θ/2 = atan2(||q⃗||, |q0|): accurate over the whole range, unlike acos(q0) near 0 and
  // asin(||q⃗||) near π; |q0| selects the shorter rotation.
  return 2. * std::atan2(q_.vec().norm(), std::abs(q_.w()));
}

Vector Quaternion::GetAxis() const {
  const double n = q_.vec().norm();
  if (!(n > 0.)) return Vector(1., 0., 0., *frame_);
  const double sign = q_.w() < 0. ? -1. : 1.;
  return Vector(q_.vec() * (sign / n), *frame_);
}

Vector Quaternion::GetRotationVector() const {
  const double n = q_.vec().norm();
  if (!(n > 0.)) return Vector(0., 0., 0., *frame_);
  const double sign = q_.w() < 0. ? -1. : 1.;
  const double angle = 2. * std::atan2(n, std::abs(q_.w()));
  return Vector(q_.vec() * (sign * angle / n), *frame_);
}

Quaternion Quaternion::FromRotationVector(const Vector& v) {
  const double angle = v.GetNorm();
  // sin(θ/2)/θ has no cancellation: std::sin is accurate down to tiny θ; the limit 1/2 is only
  // needed at (or extremely close to) θ = 0.
  const double factor = angle > 1e-150 ? std::sin(0.5 * angle) / angle : 0.5;
  const Eigen::Vector3d u = factor * v.GetEigen();
  return Quaternion(std::cos(0.5 * angle), u.x(), u.y(), u.z(), v.GetFrame());
}

Quaternion& Quaternion::SetVecFromTo(const Vector& a, const Vector& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  GRANOO_REQUIRE(!a.IsNull() && !b.IsNull(),
                 "SetVecFromTo needs two non-null vectors (a direction each)");
  frame_ = &a.GetFrame();
  const Eigen::Vector3d u = a.GetEigen() / a.GetNorm();
  const Eigen::Vector3d w = b.GetEigen() / b.GetNorm();
  const double d = u.dot(w);
  Eigen::Quaterniond q;
  if (d >= 0.) {
    // The half-angle quaternion (1 + u·w, u ∧ w), normalised; well conditioned for d >= 0.
    const Eigen::Vector3d c = u.cross(w);
    q = Eigen::Quaterniond(1. + d, c.x(), c.y(), c.z());
  } else {
    // Near-opposite directions: with s = u + w (small, computed without cancellation error),
    // 1 + u·w = ||s||²/2 and u ∧ w = u ∧ s, so no digit is lost to cancellation.
    const Eigen::Vector3d s = u + w;
    const Eigen::Vector3d c = u.cross(s);
    if (c.squaredNorm() == 0.) {
      // Exactly opposite: a half turn about any axis orthogonal to a.
      const Eigen::Vector3d n = Vector(u, *frame_).GetOrthogonalVector().GetEigen();
      q = Eigen::Quaterniond(0., n.x(), n.y(), n.z());
    } else {
      q = Eigen::Quaterniond(0.5 * s.squaredNorm(), c.x(), c.y(), c.z());
    }
  }
  q_ = Eigen::Quaterniond(q.coeffs() / q.norm());
  return *this;
}

Matrix Quaternion::ToMatrix() const {
  const double q0 = q_.w(), q1 = q_.x(), q2 = q_.y(), q3 = q_.z();
  // Thesis eq A.21 with the corrected (1,1) entry (GAP-15), the factor 2 distributed.
  return Matrix(q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2. * (q1 * q2 - q0 * q3),
                2. * (q1 * q3 + q0 * q2), //
                2. * (q1 * q2 + q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3,
                2. * (q2 * q3 - q0 * q1), //
                2. * (q1 * q3 - q0 * q2), 2. * (q2 * q3 + q0 * q1),
                q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3, *frame_);
}

Quaternion Quaternion::FromMatrix(const Matrix& matrix) {
  const Eigen::Matrix3d& m = matrix.GetEigen();
  GRANOO_REQUIRE((m.transpose() * m - Eigen::Matrix3d::Identity()).norm() <= 1e-6 &&
                     m.determinant() > 0.,
                 "FromMatrix needs a rotation matrix (orthonormal, determinant +1)");
  // Shepperd's method: compute first the largest of |q0|, |q1|, |q2|, |q3| from the diagonal
  // (4 qi² = 1 ± m00 ± m11 ± m22), then the others from the off-diagonal sums and differences,
  // dividing only by that largest component.
  const double t = m(0, 0) + m(1, 1) + m(2, 2);
  const double c[4] = {1. + t, 1. + m(0, 0) - m(1, 1) - m(2, 2), 1. - m(0, 0) + m(1, 1) - m(2, 2),
                       1. - m(0, 0) - m(1, 1) + m(2, 2)};
  const int k = static_cast<int>(std::max_element(c, c + 4) - c);
  const double r = 0.5 * std::sqrt(std::max(c[k], 0.));
  const double f = 0.25 / r;
  double w = 0., x = 0., y = 0., z = 0.;
  switch (k) {
  case 0:
    w = r;
    x = (m(2, 1) - m(1, 2)) * f;
    y = (m(0, 2) - m(2, 0)) * f;
    z = (m(1, 0) - m(0, 1)) * f;
    break;
  case 1:
    x = r;
    w = (m(2, 1) - m(1, 2)) * f;
    y = (m(0, 1) + m(1, 0)) * f;
    z = (m(0, 2) + m(2, 0)) * f;
    break;
  case 2:
    y = r;
    w = (m(0, 2) - m(2, 0)) * f;
    x = (m(0, 1) + m(1, 0)) * f;
    z = (m(1, 2) + m(2, 1)) * f;
    break;
  default:
    z = r;
    w = (m(1, 0) - m(0, 1)) * f;
    x = (m(0, 2) + m(2, 0)) * f;
    y = (m(1, 2) + m(2, 1)) * f;
    break;
  }
  Eigen::Quaterniond q(w, x, y, z);
  q.coeffs() /= q.norm();
  if (q.w() < 0.) q.coeffs() = -q.coeffs();
  return Quaternion(q, matrix.GetFrame());
}

std::ostream& operator<<(std::ostream& out, const Quaternion& q) {
  return out << '(' << q.W() << "; " << q.X() << ", " << q.Y() << ", " << q.Z() << ')';
}

} // namespace Geom
