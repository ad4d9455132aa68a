#pragma once

#include "GranOO/Geometrical/VolumeShape.hpp"

#include <Eigen/Core>

namespace Geom {

// A rectangular box (cuboid) centred at the origin of its frame, its edges along the local axes,
// with full edge lengths lx, ly, lz.
class Box : public VolumeShape {
public:
  // Preconditions: lengths > 0.
  Box(const Frame& placement, double lx, double ly, double lz);

  // Full edge lengths (lx, ly, lz) and their halves.
  const Eigen::Vector3d& GetSize() const { return size_; }
  Eigen::Vector3d GetHalfSize() const { return 0.5 * size_; }

  // lx ly lz.
  double Volume() const override;
  BoundingBox GetBoundingBox() const override;
  bool Contains(const Point& p) const override;
  const char* GetTypeName() const override { return "Box"; }

private:
  Eigen::Vector3d size_;
};

} // namespace Geom
