#pragma once

#include "GranOO/Geometrical/VolumeShape.hpp"

namespace Geom {

// A solid right circular cone of base radius R and height h. Its axis is the LOCAL X AXIS: the
// base disk is centred at the frame origin in the plane x = 0 and the apex is at local (h, 0, 0):
// 0 <= x <= h, sqrt(y² + z²) <= R (1 - x/h).
class Cone : public VolumeShape {
public:
  // Preconditions: radius > 0, height > 0.
  Cone(const Frame& placement, double radius, double height);

  double GetRadius() const { return radius_; }
  double GetHeight() const { return height_; }
  // The apex, in the global frame.
  Point GetApex() const;

  // π R² h / 3.
  double Volume() const override;
  BoundingBox GetBoundingBox() const override;
  bool Contains(const Point& p) const override;
  const char* GetTypeName() const override { return "Cone"; }

private:
  double radius_;
  double height_;
};

} // namespace Geom
