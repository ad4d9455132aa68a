#pragma once

#include "GranOO/Geometrical/Frame.hpp"
#include "GranOO/Geometrical/Matrix.hpp"
#include "GranOO/Geometrical/Vector.hpp"
#include "GranOO/Util/Contract.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <iosfwd>
#include <string>

namespace Geom {

// A quaternion Q = (q0, q⃗) = q0 + q1 i + q2 j + q3 k (thesis eq A.2) expressed in a Frame.
// A unit quaternion represents an orientation (a rotation) relative to its frame.
//
// Component order:
//  * constructor Quaternion(w, x, y, z): SCALAR FIRST, as in thesis eq A.2 and Eigen;
//  * operator[]: 0, 1, 2 are the vector part x, y, z and 3 is the scalar (real) part, as in the
//    thesis code (`Q1_F[0]*2.` is the x component of the vector part).
//
// Products, rotations and derivatives require a shared frame (contract). The Frame must outlive
// the quaternion.
class Quaternion {
public:
  // Identity (no rotation) in the global frame.
  Quaternion() : q_(Eigen::Quaterniond::Identity()), frame_(&Frame::Global()) {}
  // Scalar part w first, then the vector part (x, y, z).
  Quaternion(double w, double x, double y, double z, const Frame& frame = Frame::Global())
      : q_(w, x, y, z), frame_(&frame) {}
  // Rotation of `angle` (radians) about `axis` (normalised here; precondition: not null), in the
  // axis's frame: Q = (cos(θ/2), sin(θ/2) u) (thesis eq A.20).
  Quaternion(const Vector& axis, double angle);
  // Re-expression of the orientation q in another frame:
  // q_target = conj(R_target) • R_source • q, with R the frame orientations relative to global.
  Quaternion(const Quaternion& q, const Frame& target)
      : q_(Frame::ConvertOrientation(q.q_, *q.frame_, target)), frame_(&target) {}
  explicit Quaternion(const Eigen::Quaterniond& q, const Frame& frame = Frame::Global())
      : q_(q), frame_(&frame) {}

  double W() const { return q_.w(); }
  double X() const { return q_.x(); }
  double Y() const { return q_.y(); }
  double Z() const { return q_.z(); }
  // 0, 1, 2: vector part x, y, z; 3: scalar part (checked).
  double operator[](int i) const {
    RequireIndex(i);
    return q_.coeffs()[i];
  }
  double& operator[](int i) {
    RequireIndex(i);
    return q_.coeffs()[i];
  }
  // The vector part q⃗, in the quaternion's frame.
  Vector GetVectorPart() const { return Vector(q_.vec(), *frame_); }
  const Eigen::Quaterniond& GetEigen() const { return q_; }
  Eigen::Quaterniond& GetEigen() { return q_; }
  const Frame& GetFrame() const { return *frame_; }

  // Q̄ = (q, -q⃗) (thesis eq A.5).
  Quaternion Conjugate() const { return Quaternion(q_.conjugate(), *frame_); }
  // Q^-1 = Q̄ / ||Q||^2 (thesis eq A.8; precondition: Q ≠ 0).
  Quaternion Inverse() const;
  // ||Q|| = sqrt(q^2 + ||q⃗||^2) (thesis eq A.7).
  double GetNorm() const { return q_.norm(); }
  double GetSquaredNorm() const { return q_.squaredNorm(); }
  // Divide by the norm, in place (precondition: Q ≠ 0).
  Quaternion& Normalize() {
    RequireNonZero();
    q_.coeffs() /= q_.norm();
    return *this;
  }
  // A normalised copy (precondition: Q ≠ 0).
  Quaternion Unit() const { return Quaternion(*this).Normalize(); }
  // Four-dimensional dot product of the components (same frame).
  double Dot(const Quaternion& o) const {
    Detail::RequireSameFrame(frame_, o.frame_);
    return q_.coeffs().dot(o.q_.coeffs());
  }

  // Rotation angle in [0, π] (the shorter of the two rotations q and -q represent). Any
  // non-zero quaternion is accepted; its norm does not matter.
  double GetAngle() const;
  // Unit rotation axis matching GetAngle() (so that angle · axis is the rotation), in the
  // quaternion's frame. For the identity rotation it returns (1, 0, 0).
  Vector GetAxis() const;
  // Rotation vector angle · axis (angle in [0, π]); exact and stable near 0 and near π.
  Vector GetRotationVector() const;
  // The unit quaternion of the rotation vector v (angle ||v||, axis v/||v||), in v's frame.
  static Quaternion FromRotationVector(const Vector& v);

  // Shortest-arc rotation taking the direction of a onto the direction of b (preconditions: a
  // and b not null, same frame). The result is a unit quaternion expressed in a's frame. When a
  // and b are opposite, the axis is an arbitrary unit vector orthogonal to a (angle π).
  Quaternion& SetVecFromTo(const Vector& a, const Vector& b);

  // v' = Q • v • Q̄ (thesis eq A.20), for a unit quaternion (precondition under contracts).
  Vector Rotate(const Vector& v) const {
    Detail::RequireSameFrame(frame_, &v.GetFrame());
    RequireUnit();
#if defined(GRANOO_GEOM_RECORD_AVX512)
    Vector r{Detail::UninitializedTag{}};
    Detail::StoreRecord(&r, Detail::RecordRotate(Detail::LoadRecord(q_.coeffs().data()),
                                                 Detail::LoadRecord(&v), frame_));
    return r;
#else
    return Vector(Detail::RotateRaw(q_, v.GetEigen()), *frame_);
#endif
  }
  // v' = Q̄ • v • Q, the inverse rotation, for a unit quaternion.
  Vector UnRotate(const Vector& v) const {
    Detail::RequireSameFrame(frame_, &v.GetFrame());
    RequireUnit();
#if defined(GRANOO_GEOM_RECORD_AVX512)
    // The rotation by the conjugate (-x, -y, -z, w): a sign flip of lanes 0..2.
    const __m256d conjugate = Detail::RecordNeg(Detail::LoadRecord(q_.coeffs().data()));
    Vector r{Detail::UninitializedTag{}};
    Detail::StoreRecord(&r, Detail::RecordRotate(conjugate, Detail::LoadRecord(&v), frame_));
    return r;
#else
    return Vector(Detail::UnRotateRaw(q_, v.GetEigen()), *frame_);
#endif
  }
  // Matrix of v -> Q • v • Q̄, thesis eq A.21 with the corrected (1,1) entry (GAP-15); for a
  // unit quaternion, the rotation matrix. Expressed in the quaternion's frame.
  Matrix ToMatrix() const;
  // The unit quaternion of a rotation matrix (Shepperd's method: robust for any angle;
  // precondition under contracts: m is a rotation, orthonormal with determinant +1). The sign is
  // chosen with a non-negative scalar part, so FromMatrix(ToMatrix(q)) is q or -q.
  static Quaternion FromMatrix(const Matrix& m);
  // Time derivative of the orientation for the angular velocity omega expressed in the fixed
  // frame of the quaternion: Q̇ = (1/2) (0, ω) • Q (thesis eq A.24).
  Quaternion Derivative(const Vector& omega) const {
    Detail::RequireSameFrame(frame_, &omega.GetFrame());
    const Eigen::Quaterniond w(0., 0.5 * omega.X(), 0.5 * omega.Y(), 0.5 * omega.Z());
    return Quaternion(Detail::HamiltonRaw(w, q_), *frame_);
  }

  Quaternion& operator+=(const Quaternion& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
    q_.coeffs() += o.q_.coeffs();
    return *this;
  }
  Quaternion& operator-=(const Quaternion& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
    q_.coeffs() -= o.q_.coeffs();
    return *this;
  }
  Quaternion& operator*=(double s) {
    q_.coeffs() *= s;
    return *this;
  }
  Quaternion& operator*=(const Quaternion& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
    q_ = Detail::HamiltonRaw(q_, o.q_);
    return *this;
  }
  Quaternion operator-() const { return Quaternion(Eigen::Quaterniond(-q_.coeffs()), *frame_); }

  friend bool operator==(const Quaternion& a, const Quaternion& b) {
    return a.frame_ == b.frame_ && a.q_.coeffs() == b.q_.coeffs();
  }
  friend bool operator!=(const Quaternion& a, const Quaternion& b) { return !(a == b); }

private:
  static void RequireIndex([[maybe_unused]] int i) {
    GRANOO_REQUIRE(i >= 0 && i <= 3,
                   "index " + std::to_string(i) +
                       " out of range [0,3] for a quaternion (0,1,2: vector part, 3: scalar)");
  }
  void RequireNonZero() const {
    GRANOO_REQUIRE(q_.squaredNorm() > 0., "the null quaternion cannot be normalised or inverted");
  }
  void RequireUnit() const {
    GRANOO_REQUIRE(std::abs(q_.squaredNorm() - 1.) <= 1e-8,
                   "a rotation needs a unit quaternion: call Normalize() first");
  }

  Eigen::Quaterniond q_;
  const Frame* frame_;
};

// Hamilton product Q1 • Q2 (thesis eq A.4); for rotations, Q1 • Q2 applies Q2 then Q1.
inline Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Quaternion(Detail::HamiltonRaw(a.GetEigen(), b.GetEigen()), a.GetFrame());
}
// Q1 + Q2 (thesis eq A.3) and the other component-wise operations (used by the integrator).
inline Quaternion operator+(const Quaternion& a, const Quaternion& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Quaternion(Eigen::Quaterniond(a.GetEigen().coeffs() + b.GetEigen().coeffs()),
                    a.GetFrame());
}
inline Quaternion operator-(const Quaternion& a, const Quaternion& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Quaternion(Eigen::Quaterniond(a.GetEigen().coeffs() - b.GetEigen().coeffs()),
                    a.GetFrame());
}
inline Quaternion operator*(const Quaternion& q, double s) {
  return Quaternion(Eigen::Quaterniond(q.GetEigen().coeffs() * s), q.GetFrame());
}
inline Quaternion operator*(double s, const Quaternion& q) { return q * s; }
inline Quaternion operator/(const Quaternion& q, double s) {
  return Quaternion(Eigen::Quaterniond(q.GetEigen().coeffs() / s), q.GetFrame());
}

// Writes "(w; x, y, z)".
std::ostream& operator<<(std::ostream& out, const Quaternion& q);

} // namespace Geom
