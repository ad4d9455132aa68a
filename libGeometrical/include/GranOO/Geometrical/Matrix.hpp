#pragma once

#include "GranOO/Geometrical/Frame.hpp"
#include "GranOO/Geometrical/Vector.hpp"
#include "GranOO/Util/Contract.hpp"

#include <Eigen/Core>

#include <iosfwd>
#include <string>

namespace Geom {

// A 3x3 matrix (a linear map or second-order tensor such as an inertia tensor) expressed in a
// Frame (thesis §2.4.1). Products with vectors and matrices require a shared frame (contract). The
// Frame must outlive the matrix.
class Matrix {
public:
  // The zero matrix in the global frame.
  Matrix() : m_(Eigen::Matrix3d::Zero()), frame_(&Frame::Global()) {}
  // Components given row by row.
  Matrix(double m00, double m01, double m02, double m10, double m11, double m12, double m20,
         double m21, double m22, const Frame& frame = Frame::Global())
      : frame_(&frame) {
    m_ << m00, m01, m02, m10, m11, m12, m20, m21, m22;
  }
  // Change of frame of a tensor: M_target = P M P^T, with P the rotation taking components in
  // the source frame to components in `target`.
  Matrix(const Matrix& m, const Frame& target);
  // From Eigen components expressed in `frame` (any 3x3 expression converts).
  explicit Matrix(const Eigen::Matrix3d& m, const Frame& frame = Frame::Global())
      : m_(m), frame_(&frame) {}

  static Matrix Identity(const Frame& frame = Frame::Global()) {
    return Matrix(Eigen::Matrix3d::Identity(), frame);
  }
  static Matrix Diagonal(double a, double b, double c, const Frame& frame = Frame::Global()) {
    return Matrix(Eigen::Vector3d(a, b, c).asDiagonal().toDenseMatrix(), frame);
  }
  // Inertia tensor of a homogeneous solid sphere about its centre: (2/5) m r^2 Id (thesis §2.1.2).
  static Matrix SphereInertia(double mass, double radius, const Frame& frame = Frame::Global()) {
    return Diagonal(0.4 * mass * radius * radius, 0.4 * mass * radius * radius,
                    0.4 * mass * radius * radius, frame);
  }

  // Component (i, j), i and j in {0, 1, 2} (checked).
  double operator()(int i, int j) const {
    RequireIndex(i, j);
    return m_(i, j);
  }
  double& operator()(int i, int j) {
    RequireIndex(i, j);
    return m_(i, j);
  }
  const Eigen::Matrix3d& GetEigen() const { return m_; }
  Eigen::Matrix3d& GetEigen() { return m_; }
  const Frame& GetFrame() const { return *frame_; }

  Matrix Transpose() const { return Matrix(m_.transpose(), *frame_); }
  double Determinant() const { return m_.determinant(); }
  // Precondition: the matrix is invertible (non-zero determinant).
  Matrix Inverse() const;

  Matrix& operator+=(const Matrix& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
    m_ += o.m_;
    return *this;
  }
  Matrix& operator-=(const Matrix& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
    m_ -= o.m_;
    return *this;
  }
  Matrix& operator*=(double s) {
    m_ *= s;
    return *this;
  }

  friend bool operator==(const Matrix& a, const Matrix& b) {
    return a.frame_ == b.frame_ && a.m_ == b.m_;
  }
  friend bool operator!=(const Matrix& a, const Matrix& b) { return !(a == b); }

private:
  static void RequireIndex([[maybe_unused]] int i, [[maybe_unused]] int j) {
    GRANOO_REQUIRE(i >= 0 && i <= 2 && j >= 0 && j <= 2,
                   "index (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") out of range [0,2] for a 3x3 matrix");
  }

  Eigen::Matrix3d m_;
  const Frame* frame_;
};

inline Vector operator*(const Matrix& m, const Vector& v) {
  Detail::RequireSameFrame(&m.GetFrame(), &v.GetFrame());
  return Vector(m.GetEigen() * v.GetEigen(), v.GetFrame());
}
inline Matrix operator*(const Matrix& a, const Matrix& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Matrix(a.GetEigen() * b.GetEigen(), a.GetFrame());
}
inline Matrix operator+(const Matrix& a, const Matrix& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Matrix(a.GetEigen() + b.GetEigen(), a.GetFrame());
}
inline Matrix operator-(const Matrix& a, const Matrix& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Matrix(a.GetEigen() - b.GetEigen(), a.GetFrame());
}
inline Matrix operator*(const Matrix& m, double s) {
  return Matrix(m.GetEigen() * s, m.GetFrame());
}
inline Matrix operator*(double s, const Matrix& m) {
  return Matrix(s * m.GetEigen(), m.GetFrame());
}

// Writes the three rows.
std::ostream& operator<<(std::ostream& out, const Matrix& m);

} // namespace Geom
