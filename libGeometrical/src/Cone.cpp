#include "GranOO/Geometrical/Cone.hpp"

#include <cmath>

namespace Geom {

Cone::Cone(const Frame& placement, double radius, double height)
    : VolumeShape(placement), radius_(radius), height_(height) {
  GRANOO_REQUIRE(radius > 0. && height > 0., "cone radius and height must be positive");
}

Point Cone::GetApex() const {
  return Point(GetFrame().PointToGlobal(Eigen::Vector3d(height_, 0., 0.)), Frame::Global());
}

double Cone::Volume() const { return M_PI * radius_ * radius_ * height_ / 3.; }

BoundingBox Cone::GetBoundingBox() const {
  // Convex hull of the base disk and the apex: the union of their boxes. Base disk of normal a:
  // half extent along e_i is R sqrt(1 - a_i²).
  const Eigen::Vector3d a = GlobalAxis(0);
  const Eigen::Vector3d half(radius_ * std::sqrt(a.y() * a.y() + a.z() * a.z()),
                             radius_ * std::sqrt(a.x() * a.x() + a.z() * a.z()),
                             radius_ * std::sqrt(a.x() * a.x() + a.y() * a.y()));
  const BoundingBox base = BoundingBox::FromCenterHalfSize(GetFrame().GetOriginEigen(), half);
  const Eigen::Vector3d apex = GetApex().GetEigen();
  return base.Merge(BoundingBox(apex, apex));
}

bool Cone::Contains(const Point& p) const {
  const Eigen::Vector3d l = ToLocal(p);
  if (l.x() < 0. || l.x() > height_) return false;
  const double r = radius_ * (height_ - l.x()) / height_;
  return l.y() * l.y() + l.z() * l.z() <= r * r;
}

} // namespace Geom
