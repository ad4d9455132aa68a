#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <Eigen/Core>

#include <string>

namespace DEM {

// The continuum equivalent to a sample pulled along X, from its face sets (thesis §3.4.1):
//  * a cylinder: sets xMin, xMax and the lateral set (`radius`), DEM::EquivalentCylinder
//    (eqs 3.8-3.9 with GAP-9, docs/decisions.md "Sample construction"): section pi R^2,
//    lateral sizes (2R, 2R);
//  * a box, where the sample has no lateral set but yMin, yMax, zMin, zMax: eq 3.8 along each
//    axis, W_a = mean_aMax(a) - mean_aMin(a) + 2 r (as SampleMetrics does), section W_y W_z,
//    axis through the middle of the y and z faces.
// With useInitial the reference positions give L0, S0 and the lateral sizes.
struct TensionSpecimen {
  enum class Shape { Cylinder, Box };
  Shape shape = Shape::Cylinder;
  double length = 0.;                             // L [m]
  Eigen::Vector2d lateral = Eigen::Vector2d::Zero(); // sizes along y and z [m]
  double area = 0.;                               // S [m^2]
  Eigen::Vector3d axisOrigin = Eigen::Vector3d::Zero(); // centre of the xMin end section
  double Middle() const { return axisOrigin.x() + 0.5 * length; }

  // Throws Util::Error when the sample has neither the cylinder's nor the box's face sets.
  static TensionSpecimen Compute(const DiscreteDomain& domain, const std::string& minSet,
                                 const std::string& maxSet, const std::string& radiusSet,
                                 bool useInitial);
  static TensionSpecimen Compute(const DiscreteDomain& domain, bool useInitial) {
    return Compute(domain, "xMin", "xMax", "radius", useInitial);
  }
};

} // namespace DEM
