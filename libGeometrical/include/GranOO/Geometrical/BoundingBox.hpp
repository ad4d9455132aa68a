#pragma once

#include "GranOO/Geometrical/Point.hpp"
#include "GranOO/Util/Contract.hpp"

#include <Eigen/Core>

namespace Geom {

// An axis-aligned bounding box in the global frame: the closed set Min <= x <= Max (component
// wise). Bounds may be infinite (e.g. for a plane).
class BoundingBox {
public:
  // Precondition: min <= max component-wise.
  BoundingBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max) : min_(min), max_(max) {
    GRANOO_REQUIRE((min_.array() <= max_.array()).all(),
                   "a bounding box needs Min <= Max in each direction");
  }
  static BoundingBox FromCenterHalfSize(const Eigen::Vector3d& center,
                                        const Eigen::Vector3d& halfSize) {
    return BoundingBox(center - halfSize, center + halfSize);
  }

  const Eigen::Vector3d& GetMin() const { return min_; }
  const Eigen::Vector3d& GetMax() const { return max_; }
  Eigen::Vector3d GetCenter() const { return 0.5 * (min_ + max_); }
  Eigen::Vector3d GetSize() const { return max_ - min_; }

  // Closed box: points on the boundary are contained.
  bool Contains(const Eigen::Vector3d& globalPoint) const {
    return (globalPoint.array() >= min_.array()).all() &&
           (globalPoint.array() <= max_.array()).all();
  }
  // The point may be expressed in any frame.
  bool Contains(const Point& p) const { return Contains(Point(p, Frame::Global()).GetEigen()); }
  // Closed boxes: touching boxes intersect.
  bool Intersects(const BoundingBox& o) const {
    return (min_.array() <= o.max_.array()).all() && (o.min_.array() <= max_.array()).all();
  }
  // The smallest box holding both.
  BoundingBox Merge(const BoundingBox& o) const {
    return BoundingBox(min_.cwiseMin(o.min_), max_.cwiseMax(o.max_));
  }

private:
  Eigen::Vector3d min_;
  Eigen::Vector3d max_;
};

} // namespace Geom
