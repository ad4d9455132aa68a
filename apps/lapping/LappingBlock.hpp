#pragma once

#include "MicroParameters.hpp"

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <cstdint>

namespace Lapping {

// The silica block of the lapping scene (thesis §4.3.1-4.3.2, Fig 4.13): a cube of edge `size`
// (or `width` along X and Z, for the convergence in the block's size) periodic along X and Z, compacted by radius growth between two flat walls along Y (the
// polished bottom face and the top), the element count set by the mean radius (the thesis
// gives only r ~ 4.7 um, GAP-19: N = f V / (4/3 pi r^3 (1 + chi^2/4)) at the cooker's expected
// volume fraction f), every contact bonded by a calibrated beam (damping ratio 0.01 of Table 4.3
// by default)
// and every element of density rho_mu and of the material "silica" (the calibration's
// macroscopic E and nu, for the contacts). Sets: Silica and Block (every element), Wear
// (empty), TopWall (the layer at the top face, which carries the preload), Bottom (the
// polished face). docs/decisions.md, "Lapping block".
struct BlockOptions {
  double size = 150e-6;    // m, along Y (the depth)
  double width = 0.;       // m, along X and Z (the lapped face); 0: size (a cube)
  double radius = 4.7e-6;  // m, mean element radius
  double dispersion = 0.25;
  std::uint64_t seed = 1;
  double beamDamping = 0.01; // damping ratio of the beams' axial and bending modes, Table 4.3
};

struct LappingBlock {
  static Eigen::Vector3d Extent(const BlockOptions& options); // X, Y, Z [m]
  // The element count that gives the mean radius (Util::Error for non-physical options).
  static long ElementCount(const BlockOptions& options);
  static DEM::DiscreteDomain Cook(const BlockOptions& options, const MicroParameters& micro);
  // Util::Error naming `path` unless the domain is such a block (periodic along X and Z, not Y,
  // with the sets above).
  static void CheckBlock(const DEM::DiscreteDomain& block, const std::string& path);
};

} // namespace Lapping
