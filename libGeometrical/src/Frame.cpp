#include "GranOO/Geometrical/Frame.hpp"

#include "GranOO/Geometrical/Point.hpp"
#include "GranOO/Geometrical/Quaternion.hpp"
#include "GranOO/Geometrical/Vector.hpp"

namespace Geom {

namespace {

Eigen::Quaterniond NormalisedOrientation(const Eigen::Quaterniond& q) {
  GRANOO_REQUIRE(q.squaredNorm() > 0., "a frame orientation must be a non-zero quaternion");
  return Eigen::Quaterniond(q.coeffs() / q.norm());
}

} // namespace

Frame::Frame(const Point& origin, const Quaternion& orientation)
    : origin_(Point(origin, Global()).GetEigen()),
      orientation_(NormalisedOrientation(Quaternion(orientation, Global()).GetEigen())) {}

Frame::Frame(const Eigen::Vector3d& globalOrigin, const Eigen::Quaterniond& globalOrientation)
    : origin_(globalOrigin), orientation_(NormalisedOrientation(globalOrientation)) {}

Point Frame::GetOrigin() const { return Point(origin_, Global()); }

Quaternion Frame::GetOrientation() const { return Quaternion(orientation_, Global()); }

Vector Frame::GetXAxis() const {
  return Vector(VectorToGlobal(Eigen::Vector3d::UnitX()), Global());
}

Vector Frame::GetYAxis() const {
  return Vector(VectorToGlobal(Eigen::Vector3d::UnitY()), Global());
}

Vector Frame::GetZAxis() const {
  return Vector(VectorToGlobal(Eigen::Vector3d::UnitZ()), Global());
}

void Frame::SetOrigin(const Point& origin) { origin_ = Point(origin, Global()).GetEigen(); }

void Frame::SetOrientation(const Quaternion& orientation) {
  orientation_ = NormalisedOrientation(Quaternion(orientation, Global()).GetEigen());
}

void Frame::Set(const Point& origin, const Quaternion& orientation) {
  // Convert both before changing anything, in case they are expressed in this frame.
  const Eigen::Vector3d o = Point(origin, Global()).GetEigen();
  const Eigen::Quaterniond q = Quaternion(orientation, Global()).GetEigen();
  origin_ = o;
  orientation_ = NormalisedOrientation(q);
}

} // namespace Geom
