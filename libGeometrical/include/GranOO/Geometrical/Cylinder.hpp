#pragma once

#include "GranOO/Geometrical/VolumeShape.hpp"

namespace Geom {

// A solid circular cylinder of radius R and length L. Its axis is the LOCAL X AXIS (the GranOO
// specimen axis) and it is centred at the frame origin: -L/2 <= x <= L/2, y² + z² <= R².
class Cylinder : public VolumeShape {
public:
  // Preconditions: radius > 0, length > 0.
  Cylinder(const Frame& placement, double radius, double length);

  double GetRadius() const { return radius_; }
  double GetLength() const { return length_; }
  // Unit axis (local x) in the global frame.
  Vector GetAxis() const { return GetFrame().GetXAxis(); }

  // π R² L.
  double Volume() const override;
  BoundingBox GetBoundingBox() const override;
  bool Contains(const Point& p) const override;
  const char* GetTypeName() const override { return "Cylinder"; }

private:
  double radius_;
  double length_;
};

} // namespace Geom
