#pragma once

#include "GranOO/Geometrical/VolumeShape.hpp"

namespace Geom {

// A solid ball of radius R centred at the origin of its frame.
class Sphere : public VolumeShape {
public:
  // Precondition: radius > 0.
  Sphere(const Frame& placement, double radius);
  // Centre given in any frame; the frame has the global orientation.
  Sphere(const Point& centre, double radius);

  double GetRadius() const { return radius_; }
  void SetRadius(double radius);
  // The centre, in the global frame.
  Point GetCenter() const { return GetFrame().GetOrigin(); }

  // 4/3 π R³.
  double Volume() const override;
  BoundingBox GetBoundingBox() const override;
  bool Contains(const Point& p) const override;
  const char* GetTypeName() const override { return "Sphere"; }

private:
  double radius_;
};

} // namespace Geom
