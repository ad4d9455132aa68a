#pragma once

#include "GranOO/Geometrical/Shape.hpp"
#include "GranOO/Util/Contract.hpp"

namespace Geom {

// A surface of zero thickness (thesis Fig 2.8): Rectangle, Disk, Plane. Contains() accepts points
// within GetTolerance() (an absolute distance, default 1e-12 length units) of the surface, so that
// the rounding of a change of frame does not reject points lying on it.
class SurfaceShape : public Shape {
public:
  static constexpr double kDefaultTolerance = 1e-12;

  virtual double Area() const = 0;

  double GetTolerance() const { return tolerance_; }
  void SetTolerance(double tolerance) {
    GRANOO_REQUIRE(tolerance >= 0., "a surface tolerance must be non-negative");
    tolerance_ = tolerance;
  }

protected:
  explicit SurfaceShape(const Frame& placement) : Shape(placement) {}

private:
  double tolerance_ = kDefaultTolerance;
};

} // namespace Geom
