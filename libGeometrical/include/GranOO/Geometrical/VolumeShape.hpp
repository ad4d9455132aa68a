#pragma once

#include "GranOO/Geometrical/Shape.hpp"

namespace Geom {

// A solid (thesis Fig 2.8): Sphere, Box, Cylinder, Cone.
class VolumeShape : public Shape {
public:
  virtual double Volume() const = 0;

protected:
  explicit VolumeShape(const Frame& placement) : Shape(placement) {}
};

} // namespace Geom
