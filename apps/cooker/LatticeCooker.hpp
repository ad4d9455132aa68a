#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <Eigen/Core>

#include <string>

// Samples built without compaction, for tests and first runs (the compaction cooker comes with
// its own issue): a chain of touching spheres, and a face-centred cubic packing cut to a
// cylinder or a box. Both tie every pair of touching elements with a Plain bond and name the
// face sets the plugins expect.
struct LatticeCooker {
  // N spheres of radius r along x, centres 2r apart from the origin; sets xMin, xMax.
  static DEM::DiscreteDomain Chain(int count, double radius, double density);

  // Cylinder of axis x centred on the origin (length along x, radius in y-z) or box centred on
  // the origin; the sphere radius is chosen so the shape holds about `count` elements.
  // Sets: xMin, xMax, radius (lateral surface) for cylinders; xMin … zMax for boxes.
  static DEM::DiscreteDomain Cylinder(double length, double radius, int count, double density);
  static DEM::DiscreteDomain Box(const Eigen::Vector3d& size, int count, double density);
};
