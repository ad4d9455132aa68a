#include "GranOO/Geometrical/Plane.hpp"

#include "GranOO/Geometrical/Quaternion.hpp"

#include <cmath>
#include <limits>

namespace Geom {

namespace {

Frame PlaneFrame(const Point& point, const Vector& normal) {
  GRANOO_REQUIRE(!normal.IsNull(), "a plane needs a non-null normal");
  const Vector n(normal, Frame::Global());
  Quaternion q;
  q.SetVecFromTo(Vector(0., 0., 1.), n);
  return Frame(Point(point, Frame::Global()), q);
}

} // namespace

Plane::Plane(const Point& point, const Vector& normal)
    : SurfaceShape(PlaneFrame(point, normal)),
      normal_(Vector(normal, Frame::Global()).Unit().GetEigen()) {}

double Plane::SignedDistance(const Point& p) const {
  return normal_.dot(Point(p, Frame::Global()).GetEigen() - GetFrame().GetOriginEigen());
}

Point Plane::Project(const Point& p) const {
  const Eigen::Vector3d g = Point(p, Frame::Global()).GetEigen();
  return Point(g - normal_.dot(g - GetFrame().GetOriginEigen()) * normal_, Frame::Global());
}

void Plane::SetOrientation(const Quaternion& orientation) {
  Shape::SetOrientation(orientation);
  normal_ = GlobalAxis(2);
}

double Plane::Area() const { return std::numeric_limits<double>::infinity(); }

BoundingBox Plane::GetBoundingBox() const {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d min = Eigen::Vector3d::Constant(-inf);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(inf);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (normal_[j] == 0. && normal_[k] == 0.) {
      // Normal along e_i: the plane is x_i = const.
      min[i] = max[i] = GetFrame().GetOriginEigen()[i];
    }
  }
  return BoundingBox(min, max);
}

bool Plane::Contains(const Point& p) const { return std::abs(SignedDistance(p)) <= GetTolerance(); }

} // namespace Geom
