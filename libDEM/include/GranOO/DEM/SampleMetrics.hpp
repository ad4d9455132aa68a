#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace DEM {

// Quality figures of a bonded sample (thesis §3.3, §3.4.1), shared by `cooker` and
// `granoo info`:
//
// * coordination = 2 x intact bonds / spheres (a cooked sample has one bond per contact);
// * radius statistics and the dispersion chi = (Rmax - Rmin) / mean R (thesis eq 3.6);
// * the equivalent continuous shape, found from the face sets: a cylinder (sets xMin, xMax,
//   radius; DEM::EquivalentCylinder, eqs 3.8-3.9 with GAP-9: docs/decisions.md, Sample
//   construction) or a box (sets xMin ... zMax; along each axis a the same rule as eq 3.8,
//   L_a = mean_aMax(a) - mean_aMin(a) + 2 r). A sample with neither has no shape and no volume
//   fractions;
// * volume_fraction = total sphere volume / equivalent volume;
// * interior_volume_fraction: the sphere volume inside the equivalent shape shrunk by two mean
//   diameters (4 r) on every side, over that region's volume. Spheres cut by the region's
//   boundary count by the part inside (Gauss-Legendre quadrature, exact circle-circle lens
//   areas for the cylinder), so the estimate has no boundary bias;
// * the anisotropy e of the intact bonds' directions (current positions) on the 320-facet
//   geodesic sphere, and e_noise for as many random directions (DEM::FabricAnisotropy).
struct SampleMetrics {
  enum class Shape { None, Cylinder, Box };
  static const char* ShapeName(Shape shape);

  Shape shape = Shape::None;
  std::size_t elements = 0; // spheres
  std::size_t bonds = 0;    // intact bonds between spheres
  double coordination = 0.;
  double radiusMean = 0., radiusMin = 0., radiusMax = 0., dispersion = 0.;
  double sphereVolume = 0.; // sum of 4/3 pi r^3

  // Equivalent shape. Cylinder: axis along x from `origin` (centre of the xMin disc), `length`,
  // `radius`. Box: `origin` is its min corner, `size` its edges.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double length = 0., radius = 0.;
  double volume = 0.;
  double volumeFraction = 0.;
  double interiorMargin = 0.; // 4 x mean radius
  double interiorVolume = 0.;
  double interiorVolumeFraction = 0.; // 0 when the region is empty (sample too thin)

  std::size_t anisotropyContacts = 0;
  double anisotropy = 0., anisotropyNoise = 0.;

  static SampleMetrics Compute(const DiscreteDomain& domain);

  // The volume of a sphere inside the cylinder of axis x, x in [x0, x1], radius rc around
  // (yc, zc), and inside the box [lo, hi]: exact for whole spheres, quadrature for cut ones.
  static double SphereInCylinder(const Eigen::Vector3d& centre, double r, double x0, double x1,
                                 double yc, double zc, double rc);
  static double SphereInBox(const Eigen::Vector3d& centre, double r, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi);
};

} // namespace DEM
