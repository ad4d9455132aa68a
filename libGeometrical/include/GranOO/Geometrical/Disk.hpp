#pragma once

#include "GranOO/Geometrical/SurfaceShape.hpp"

namespace Geom {

// A disk of radius R in the LOCAL XY PLANE, centred at the frame origin (normal: local z).
class Disk : public SurfaceShape {
public:
  // Precondition: radius > 0.
  Disk(const Frame& placement, double radius);

  double GetRadius() const { return radius_; }

  // π R².
  double Area() const override;
  BoundingBox GetBoundingBox() const override;
  bool Contains(const Point& p) const override;
  const char* GetTypeName() const override { return "Disk"; }

private:
  double radius_;
};

} // namespace Geom
