#include "GranOO/Geometrical/Box.hpp"

namespace Geom {

Box::Box(const Frame& placement, double lx, double ly, double lz)
    : VolumeShape(placement), size_(lx, ly, lz) {
  GRANOO_REQUIRE(lx > 0. && ly > 0. && lz > 0., "box edge lengths must be positive");
}

double Box::Volume() const { return size_.x() * size_.y() * size_.z(); }

BoundingBox Box::GetBoundingBox() const {
  // Half extent along global axis i: sum over the local axes j of |(e_j)_i| h_j.
  const Eigen::Vector3d h = GetHalfSize();
  const Eigen::Vector3d half = GlobalAxis(0).cwiseAbs() * h.x() + GlobalAxis(1).cwiseAbs() * h.y() +
                               GlobalAxis(2).cwiseAbs() * h.z();
  return BoundingBox::FromCenterHalfSize(GetFrame().GetOriginEigen(), half);
}

bool Box::Contains(const Point& p) const {
  const Eigen::Vector3d local = ToLocal(p);
  return (local.cwiseAbs().array() <= GetHalfSize().array()).all();
}

} // namespace Geom
