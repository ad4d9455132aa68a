#include "GranOO/Geometrical/Sphere.hpp"

#include <cmath>

namespace Geom {

Sphere::Sphere(const Frame& placement, double radius) : VolumeShape(placement), radius_(radius) {
  GRANOO_REQUIRE(radius > 0., "a sphere radius must be positive");
}

Sphere::Sphere(const Point& centre, double radius)
    : Sphere(Frame(Point(centre, Frame::Global()).GetEigen(), Eigen::Quaterniond::Identity()),
             radius) {}

void Sphere::SetRadius(double radius) {
  GRANOO_REQUIRE(radius > 0., "a sphere radius must be positive");
  radius_ = radius;
}

double Sphere::Volume() const { return 4. / 3. * M_PI * radius_ * radius_ * radius_; }

BoundingBox Sphere::GetBoundingBox() const {
  return BoundingBox::FromCenterHalfSize(GetFrame().GetOriginEigen(),
                                         Eigen::Vector3d::Constant(radius_));
}

bool Sphere::Contains(const Point& p) const {
  const Eigen::Vector3d d = Point(p, Frame::Global()).GetEigen() - GetFrame().GetOriginEigen();
  return d.squaredNorm() <= radius_ * radius_;
}

} // namespace Geom
