#pragma once

#include "GranOO/Geometrical/Frame.hpp"
#include "GranOO/Util/Contract.hpp"

#include <Eigen/Core>

#include <cmath>
#include <iosfwd>
#include <string>

namespace Geom {

class Point;

// A free 3D vector: Cartesian components (Eigen::Vector3d) expressed in a Frame (SPEC §3.3).
// Binary operations require both operands to be expressed in the same frame (contract
// "mixing coordinates of different frames"); convert first with Vector(v, frame). Changing the
// frame of a vector applies the rotations only. The Frame must outlive the vector.
//
// Beware of C++ precedence: `^` (cross product) binds more loosely than `+`, `-`, `*`, so write
// `(a ^ b) + c`, or use Cross().
class Vector {
public:
  // Null vector in the global frame.
  Vector() : v_(Eigen::Vector3d::Zero()), frame_(&Frame::Global()) {}
  Vector(double x, double y, double z) : v_(x, y, z), frame_(&Frame::Global()) {}
  Vector(double x, double y, double z, const Frame& frame) : v_(x, y, z), frame_(&frame) {}
  // The vector from a to b, b - a. Precondition: a and b are expressed in the same frame.
  Vector(const Point& a, const Point& b);
  // Change of frame: the same geometric vector, with components expressed in `target`.
  Vector(const Vector& v, const Frame& target)
      : v_(Frame::ConvertVector(v.v_, *v.frame_, target)), frame_(&target) {}
  // From Eigen components expressed in `frame` (any 3-vector expression converts). Deliberately
  // not a template on Eigen::MatrixBase: copying a plain Vector3d keeps loops over arrays of
  // vectors vectorisable by the compiler, which the generic Eigen construction path defeats.
  explicit Vector(const Eigen::Vector3d& v, const Frame& frame = Frame::Global())
      : v_(v), frame_(&frame) {}

  double X() const { return v_.x(); }
  double Y() const { return v_.y(); }
  double Z() const { return v_.z(); }
  double& X() { return v_.x(); }
  double& Y() { return v_.y(); }
  double& Z() { return v_.z(); }
  // Component i in {0, 1, 2} (checked: a 3D vector has no 4th component, SPEC §3.3).
  double operator[](int i) const {
    RequireIndex(i);
    return v_[i];
  }
  double& operator[](int i) {
    RequireIndex(i);
    return v_[i];
  }
  const Eigen::Vector3d& GetEigen() const { return v_; }
  Eigen::Vector3d& GetEigen() { return v_; }
  const Frame& GetFrame() const { return *frame_; }

  Vector& operator+=(const Vector& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
    v_ += o.v_;
    return *this;
  }
  Vector& operator-=(const Vector& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
    v_ -= o.v_;
    return *this;
  }
  Vector& operator*=(double s) {
    v_ *= s;
    return *this;
  }
  Vector& operator/=(double s) {
    v_ /= s;
    return *this;
  }
  Vector operator-() const { return Vector(-v_, *frame_); }

  double Dot(const Vector& o) const {
    Detail::RequireSameFrame(frame_, o.frame_);
    return v_.dot(o.v_);
  }
  Vector Cross(const Vector& o) const {
    Detail::RequireSameFrame(frame_, o.frame_);
    return Vector(v_.cross(o.v_), *frame_);
  }

  double GetNorm() const { return v_.norm(); }
  double GetSquaredNorm() const { return v_.squaredNorm(); }
  // This vector divided by its norm (precondition: not null).
  Vector Unit() const {
    RequireNotNull();
    return Vector(v_ / v_.norm(), *frame_);
  }
  // Divide this vector by its norm, in place (precondition: not null).
  Vector& Normalize() {
    RequireNotNull();
    v_ /= v_.norm();
    return *this;
  }
  // True when the norm is at most tol; with tol = 0, when every component is exactly zero.
  bool IsNull(double tol = 0.) const {
    if (tol == 0.) return v_.x() == 0. && v_.y() == 0. && v_.z() == 0.;
    return v_.norm() <= tol;
  }
  // A unit vector orthogonal to this one, in the same frame. Robust for any input: built from
  // the cross product with the coordinate axis of the smallest component, after scaling, so it
  // never underflows. For the null vector (orthogonal to everything) it returns (1, 0, 0).
  Vector GetOrthogonalVector() const;

  friend bool operator==(const Vector& a, const Vector& b) {
    return a.frame_ == b.frame_ && a.v_ == b.v_;
  }
  friend bool operator!=(const Vector& a, const Vector& b) { return !(a == b); }

private:
  static void RequireIndex([[maybe_unused]] int i) {
    GRANOO_REQUIRE(i >= 0 && i <= 2,
                   "index " + std::to_string(i) + " out of range [0,2] for a 3D vector");
  }
  void RequireNotNull() const {
    GRANOO_REQUIRE(!IsNull(), "cannot normalise the null vector (its direction is undefined)");
  }

  Eigen::Vector3d v_;
  const Frame* frame_;
};

inline Vector operator+(const Vector& a, const Vector& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Vector(a.GetEigen() + b.GetEigen(), a.GetFrame());
}
inline Vector operator-(const Vector& a, const Vector& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Vector(a.GetEigen() - b.GetEigen(), a.GetFrame());
}
inline Vector operator*(const Vector& v, double s) {
  return Vector(v.GetEigen() * s, v.GetFrame());
}
inline Vector operator*(double s, const Vector& v) {
  return Vector(s * v.GetEigen(), v.GetFrame());
}
inline Vector operator/(const Vector& v, double s) {
  return Vector(v.GetEigen() / s, v.GetFrame());
}
// Dot product (thesis style, `v * w`).
inline double operator*(const Vector& a, const Vector& b) { return a.Dot(b); }
// Cross product (the thesis's ∧). Mind the precedence: parenthesise `(a ^ b)`.
inline Vector operator^(const Vector& a, const Vector& b) { return a.Cross(b); }

// Writes "(x, y, z)".
std::ostream& operator<<(std::ostream& out, const Vector& v);

} // namespace Geom

// Vector(const Point&, const Point&) is defined inline in Point.hpp.
#include "GranOO/Geometrical/Point.hpp"
