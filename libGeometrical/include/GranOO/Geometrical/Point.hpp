#pragma once

#include "GranOO/Geometrical/Frame.hpp"
#include "GranOO/Geometrical/Vector.hpp"
#include "GranOO/Util/Contract.hpp"

#include <Eigen/Core>

#include <iosfwd>
#include <string>

namespace Geom {

// A point: Cartesian coordinates (Eigen::Vector3d) expressed in a Frame (SPEC §3.3). Changing
// the frame of a point applies the rotations and the origin translations. Binary operations
// require a shared frame (contract). The Frame must outlive the point.
class Point {
public:
  // The origin of the global frame.
  Point() : p_(Eigen::Vector3d::Zero()), frame_(&Frame::Global()) {}
  Point(double x, double y, double z) : p_(x, y, z), frame_(&Frame::Global()) {}
  Point(double x, double y, double z, const Frame& frame) : p_(x, y, z), frame_(&frame) {}
  // Change of frame: the same geometric point, with coordinates expressed in `target`.
  Point(const Point& p, const Frame& target)
      : p_(Frame::ConvertPoint(p.p_, *p.frame_, target)), frame_(&target) {}
  // From Eigen coordinates expressed in `frame` (any 3-vector expression converts; not a
  // template, for the reason given in Vector.hpp).
  explicit Point(const Eigen::Vector3d& p, const Frame& frame = Frame::Global())
      : p_(p), frame_(&frame) {}

  double X() const { return p_.x(); }
  double Y() const { return p_.y(); }
  double Z() const { return p_.z(); }
  double& X() { return p_.x(); }
  double& Y() { return p_.y(); }
  double& Z() { return p_.z(); }
  // Coordinate i in {0, 1, 2} (checked).
  double operator[](int i) const {
    RequireIndex(i);
    return p_[i];
  }
  double& operator[](int i) {
    RequireIndex(i);
    return p_[i];
  }
  const Eigen::Vector3d& GetEigen() const { return p_; }
  Eigen::Vector3d& GetEigen() { return p_; }
  const Frame& GetFrame() const { return *frame_; }

  // The vector from the origin of the point's frame to the point, in the same frame.
  Vector GetPositionVector() const { return Vector(p_, *frame_); }

  Point& operator+=(const Vector& v) {
    Detail::RequireSameFrame(frame_, &v.GetFrame());
    p_ += v.GetEigen();
    return *this;
  }
  Point& operator-=(const Vector& v) {
    Detail::RequireSameFrame(frame_, &v.GetFrame());
    p_ -= v.GetEigen();
    return *this;
  }

  friend bool operator==(const Point& a, const Point& b) {
    return a.frame_ == b.frame_ && a.p_ == b.p_;
  }
  friend bool operator!=(const Point& a, const Point& b) { return !(a == b); }

private:
  static void RequireIndex([[maybe_unused]] int i) {
    GRANOO_REQUIRE(i >= 0 && i <= 2,
                   "index " + std::to_string(i) + " out of range [0,2] for a 3D point");
  }

  Eigen::Vector3d p_;
  const Frame* frame_;
};

inline Point operator+(const Point& p, const Vector& v) {
  Detail::RequireSameFrame(&p.GetFrame(), &v.GetFrame());
  return Point(p.GetEigen() + v.GetEigen(), p.GetFrame());
}
inline Point operator-(const Point& p, const Vector& v) {
  Detail::RequireSameFrame(&p.GetFrame(), &v.GetFrame());
  return Point(p.GetEigen() - v.GetEigen(), p.GetFrame());
}
// The vector from b to a: a - b.
inline Vector operator-(const Point& a, const Point& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return Vector(a.GetEigen() - b.GetEigen(), a.GetFrame());
}
// Euclidean distance between two points of the same frame.
inline double Distance(const Point& a, const Point& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
  return (a.GetEigen() - b.GetEigen()).norm();
}

inline Vector::Vector(const Point& a, const Point& b) : Vector(b - a) {}

// Writes "(x, y, z)".
std::ostream& operator<<(std::ostream& out, const Point& p);

} // namespace Geom
