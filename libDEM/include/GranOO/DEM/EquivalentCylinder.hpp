#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <Eigen/Core>

#include <string>

namespace DEM {

// The continuous cylinder equivalent to a discrete sample whose axis is along X (thesis §3.4.1,
// eqs 3.8-3.9 with the GAP-9 corrections of docs/decisions.md, Sample construction):
//
//   L = mean_{xMax}(x) - mean_{xMin}(x) + 2 r       (eq 3.8 corrected: the xMin mean is subtracted)
//   R = mean_{radius} sqrt((y - yc)^2 + (z - zc)^2) + r                              (eq 3.9)
//
// r is the mean element radius of the whole domain, and (yc, zc) the centroid of the whole
// domain's cross-section (mean y, z of all elements), so the axis need not pass through O
// (GAP-9: "translate the positions first"). With useInitial the reference positions
// (ElementArrays::initialPosition) are used instead of the current ones, which gives L0 and R0.
struct EquivalentCylinder {
  double length = 0.;         // L [m]
  double radius = 0.;         // R [m]
  // Centre of the xMin end disc, (mean_xMin(x) - r, yc, zc) [m].
  Eigen::Vector3d axisOrigin = Eigen::Vector3d::Zero();
  double volume = 0.;         // pi R^2 L [m^3]

  // Throws Util::Error when a set is unknown or empty.
  static EquivalentCylinder Compute(const DiscreteDomain& domain, const std::string& minSet,
                                    const std::string& maxSet, const std::string& radiusSet,
                                    bool useInitial);
  static EquivalentCylinder Compute(const DiscreteDomain& domain, const ElementSet& minSet,
                                    const ElementSet& maxSet, const ElementSet& radiusSet,
                                    bool useInitial);
};

} // namespace DEM
