#pragma once

#include "GranOO/Geometrical/SurfaceShape.hpp"

namespace Geom {

// A rectangle of side lengths lx, ly in the LOCAL XY PLANE, centred at the frame origin
// (normal: local z).
class Rectangle : public SurfaceShape {
public:
  // Preconditions: lengths > 0.
  Rectangle(const Frame& placement, double lx, double ly);

  double GetLengthX() const { return lx_; }
  double GetLengthY() const { return ly_; }

  // lx ly.
  double Area() const override;
  BoundingBox GetBoundingBox() const override;
  bool Contains(const Point& p) const override;
  const char* GetTypeName() const override { return "Rectangle"; }

private:
  double lx_;
  double ly_;
};

} // namespace Geom
