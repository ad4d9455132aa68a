#include "GranOO/Geometrical/Rectangle.hpp"

#include <cmath>

namespace Geom {

Rectangle::Rectangle(const Frame& placement, double lx, double ly)
    : SurfaceShape(placement), lx_(lx), ly_(ly) {
  GRANOO_REQUIRE(lx > 0. && ly > 0., "rectangle side lengths must be positive");
}

double Rectangle::Area() const { return lx_ * ly_; }

BoundingBox Rectangle::GetBoundingBox() const {
  const Eigen::Vector3d half =
      GlobalAxis(0).cwiseAbs() * (0.5 * lx_) + GlobalAxis(1).cwiseAbs() * (0.5 * ly_);
  return BoundingBox::FromCenterHalfSize(GetFrame().GetOriginEigen(), half);
}

bool Rectangle::Contains(const Point& p) const {
  const Eigen::Vector3d l = ToLocal(p);
  return std::abs(l.z()) <= GetTolerance() && std::abs(l.x()) <= 0.5 * lx_ &&
         std::abs(l.y()) <= 0.5 * ly_;
}

} // namespace Geom
