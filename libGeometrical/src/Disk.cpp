#include "GranOO/Geometrical/Disk.hpp"

#include <cmath>

namespace Geom {

Disk::Disk(const Frame& placement, double radius) : SurfaceShape(placement), radius_(radius) {
  GRANOO_REQUIRE(radius > 0., "a disk radius must be positive");
}

double Disk::Area() const { return M_PI * radius_ * radius_; }

BoundingBox Disk::GetBoundingBox() const {
  // Normal n (unit): half extent along e_i is R sqrt(1 - n_i²) = R sqrt(n_j² + n_k²).
  const Eigen::Vector3d n = GlobalAxis(2);
  const Eigen::Vector3d half(radius_ * std::sqrt(n.y() * n.y() + n.z() * n.z()),
                             radius_ * std::sqrt(n.x() * n.x() + n.z() * n.z()),
                             radius_ * std::sqrt(n.x() * n.x() + n.y() * n.y()));
  return BoundingBox::FromCenterHalfSize(GetFrame().GetOriginEigen(), half);
}

bool Disk::Contains(const Point& p) const {
  const Eigen::Vector3d l = ToLocal(p);
  return std::abs(l.z()) <= GetTolerance() && l.x() * l.x() + l.y() * l.y() <= radius_ * radius_;
}

} // namespace Geom
