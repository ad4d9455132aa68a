#include "GranOO/Geometrical/Cylinder.hpp"

#include <cmath>

namespace Geom {

Cylinder::Cylinder(const Frame& placement, double radius, double length)
    : VolumeShape(placement), radius_(radius), length_(length) {
  GRANOO_REQUIRE(radius > 0. && length > 0., "cylinder radius and length must be positive");
}

double Cylinder::Volume() const { return M_PI * radius_ * radius_ * length_; }

BoundingBox Cylinder::GetBoundingBox() const {
  // Axis a (unit): the cylinder is the sweep of a disk of radius R and normal a along L a. A
  // disk's half extent along e_i is R sqrt(1 - a_i²) = R sqrt(a_j² + a_k²) (written this way to
  // stay exact when a is a coordinate axis), hence half_i = |a_i| L/2 + R sqrt(1 - a_i²).
  const Eigen::Vector3d a = GlobalAxis(0);
  const Eigen::Vector3d half(
      std::abs(a.x()) * 0.5 * length_ + radius_ * std::sqrt(a.y() * a.y() + a.z() * a.z()),
      std::abs(a.y()) * 0.5 * length_ + radius_ * std::sqrt(a.x() * a.x() + a.z() * a.z()),
      std::abs(a.z()) * 0.5 * length_ + radius_ * std::sqrt(a.x() * a.x() + a.y() * a.y()));
  return BoundingBox::FromCenterHalfSize(GetFrame().GetOriginEigen(), half);
}

bool Cylinder::Contains(const Point& p) const {
  const Eigen::Vector3d l = ToLocal(p);
  return std::abs(l.x()) <= 0.5 * length_ && l.y() * l.y() + l.z() * l.z() <= radius_ * radius_;
}

} // namespace Geom
