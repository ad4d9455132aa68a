#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace DEM {

// The outer surface of a set of elements seen along a direction (thesis Appendix K, the abraded
// surface of the lapping block): lines parallel to `direction` through the nodes of a square
// grid of step `spacing` laid across the set (in the plane normal to the direction, over the
// members' extent); along each line, the member it crosses farthest along the direction
// belongs to the surface. Each member marks the nodes within its radius of its centre, so the
// cost is O(N (r / spacing)^2), not O(N x nodes).
//
// In a periodic domain the direction must be a coordinate axis that is not periodic; the grid
// then lies along the two other axes and, along a periodic one, tiles its period (the step
// stretched to divide it), the members seen at their wrapped positions.
struct ExternalSurface {
  // The surface members, in increasing index order. Util::Error for a zero or non-finite
  // direction, a non-positive spacing, or a direction the periodicity forbids.
  static std::vector<std::uint32_t> Find(const DiscreteDomain& domain,
                                         const std::vector<std::uint32_t>& members,
                                         const Eigen::Vector3d& direction, double spacing);
};

} // namespace DEM
