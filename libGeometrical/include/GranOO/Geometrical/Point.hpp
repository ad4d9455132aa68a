#pragma once

#include "GranOO/Geometrical/Frame.hpp"
#include "GranOO/Geometrical/Vector.hpp"
#include "GranOO/Util/Contract.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <iosfwd>
#include <string>
#include <type_traits>

namespace Geom {

// A point: Cartesian coordinates (Eigen::Vector3d) expressed in a Frame (thesis §2.4.1). Changing
// the frame of a point applies the rotations and the origin translations. Binary operations
// require a shared frame (contract). The Frame must outlive the point.
//
// Layout: the 32-byte record {x, y, z, frame pointer} of Vector, aligned on 32, with the same
// one-load, one-store constructors, copies and component-wise operators (see Vector.hpp).
class alignas(32) Point {
public:
  // The origin of the global frame.
  Point() { Assign(0., 0., 0., &Frame::Global()); }
  Point(double x, double y, double z) { Assign(x, y, z, &Frame::Global()); }
  Point(double x, double y, double z, const Frame& frame) { Assign(x, y, z, &frame); }
  // Change of frame: the same geometric point, with coordinates expressed in `target`.
  Point(const Point& p, const Frame& target)
      : Point(Frame::ConvertPoint(p.p_, *p.frame_, target), target) {}
  // From Eigen coordinates expressed in `frame` (any 3-vector expression converts; not a
  // template, for the reason given in Vector.hpp).
  explicit Point(const Eigen::Vector3d& p, const Frame& frame = Frame::Global()) {
    Assign(p.x(), p.y(), p.z(), &frame);
  }
  // Internal: uninitialised coordinates and frame, for the operators that store a whole record.
  explicit Point(Detail::UninitializedTag) {}
#if defined(__AVX__)
  // Whole-record copies, as Vector's.
  Point(const Point& o) noexcept { Detail::StoreRecord(this, Detail::LoadRecord(&o)); }
  Point& operator=(const Point& o) noexcept {
    Detail::StoreRecord(this, Detail::LoadRecord(&o));
    return *this;
  }
#endif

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
  Vector GetPositionVector() const {
#if defined(__AVX__)
    Vector r{Detail::UninitializedTag{}};
    Detail::StoreRecord(&r, Detail::LoadRecord(this));
    return r;
#else
    return Vector(p_, *frame_);
#endif
  }

  Point& operator+=(const Vector& v) {
    Detail::RequireSameFrame(frame_, &v.GetFrame());
#if defined(__AVX__)
    Detail::StoreRecord(this, Detail::RecordAdd(Detail::LoadRecord(this), Detail::LoadRecord(&v)));
#else
    p_ += v.GetEigen();
#endif
    return *this;
  }
  Point& operator-=(const Vector& v) {
    Detail::RequireSameFrame(frame_, &v.GetFrame());
#if defined(__AVX__)
    Detail::StoreRecord(this, Detail::RecordSub(Detail::LoadRecord(this), Detail::LoadRecord(&v)));
#else
    p_ -= v.GetEigen();
#endif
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

  // Writes the coordinates and the frame (one 256-bit store under AVX).
  void Assign(double x, double y, double z, const Frame* frame) {
#if defined(__AVX__)
    Detail::StoreRecord(this, Detail::MakeRecord(x, y, z, frame));
#else
    p_ = Eigen::Vector3d(x, y, z);
    frame_ = frame;
#endif
  }

  // The record layout shared with Vector (a member so that it sees the private data).
  static constexpr bool CheckLayout() {
    static_assert(std::is_standard_layout_v<Point>, "Point must stay standard-layout");
    static_assert(sizeof(Point) == 32 && alignof(Point) == 32, "Point is a 32-byte record");
    static_assert(offsetof(Point, p_) == 0 && offsetof(Point, frame_) == 24,
                  "Point is laid out {x, y, z, frame}");
    return true;
  }

  Eigen::Vector3d p_;
  const Frame* frame_;
};

inline Point operator+(const Point& p, const Vector& v) {
  Detail::RequireSameFrame(&p.GetFrame(), &v.GetFrame());
#if defined(__AVX__)
  Point r{Detail::UninitializedTag{}};
  Detail::StoreRecord(&r, Detail::RecordAdd(Detail::LoadRecord(&p), Detail::LoadRecord(&v)));
  return r;
#else
  return Point(p.GetEigen() + v.GetEigen(), p.GetFrame());
#endif
}
inline Point operator-(const Point& p, const Vector& v) {
  Detail::RequireSameFrame(&p.GetFrame(), &v.GetFrame());
#if defined(__AVX__)
  Point r{Detail::UninitializedTag{}};
  Detail::StoreRecord(&r, Detail::RecordSub(Detail::LoadRecord(&p), Detail::LoadRecord(&v)));
  return r;
#else
  return Point(p.GetEigen() - v.GetEigen(), p.GetFrame());
#endif
}
// The vector from b to a: a - b.
inline Vector operator-(const Point& a, const Point& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
#if defined(__AVX__)
  Vector r{Detail::UninitializedTag{}};
  Detail::StoreRecord(&r, Detail::RecordSub(Detail::LoadRecord(&a), Detail::LoadRecord(&b)));
  return r;
#else
  return Vector(a.GetEigen() - b.GetEigen(), a.GetFrame());
#endif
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
