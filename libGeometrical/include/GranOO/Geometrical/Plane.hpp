#pragma once

#include "GranOO/Geometrical/SurfaceShape.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include <Eigen/Core>

namespace Geom {

// An infinite plane through a point with a unit normal (walls, the lapping tool). Its frame has
// its origin at the point and its local z axis along the normal; the normal is also stored
// exactly (normalised once), so axis-aligned planes are exact.
class Plane : public SurfaceShape {
public:
  // point and normal may be expressed in any frames (precondition: normal not null).
  Plane(const Point& point, const Vector& normal);

  // Unit normal and the reference point, in the global frame.
  Vector GetNormal() const { return Vector(normal_, Frame::Global()); }
  Point GetPoint() const { return GetFrame().GetOrigin(); }
  // n · (p - point): positive on the side the normal points to.
  double SignedDistance(const Point& p) const;
  // Orthogonal projection of p onto the plane, in the global frame.
  Point Project(const Point& p) const;

  // The normal follows the rotation (new normal = new local z axis).
  void SetOrientation(const Quaternion& orientation) override;

  // Infinite.
  double Area() const override;
  // Infinite, except along the normal when the normal is a coordinate axis (then flat).
  BoundingBox GetBoundingBox() const override;
  // |SignedDistance(p)| <= GetTolerance().
  bool Contains(const Point& p) const override;
  const char* GetTypeName() const override { return "Plane"; }

private:
  Eigen::Vector3d normal_;
};

} // namespace Geom
