#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

namespace DEM {

// Critical time step of SPEC eq 4.13, t_os = min_i sqrt(M_i / K_i), taken per element over
// both its translational and rotational degrees of freedom: K_i sums, over the element's intact
// bonds, the stiffest of the axial (ES/L) and clamped transverse (12EI/L^3) stiffnesses, and the
// rotational K_i the stiffest of bending (4EI/L) and torsion (GIo/L). ComputeOptimalTimeStep
// multiplies it by its Ratio (the 1/k of eq 4.13, k >= 2 pi). Elements without bonds are
// ignored; a domain with no stiffness at all gives +infinity.
struct CriticalTimeStep {
  static double Compute(DiscreteDomain& domain);
};

} // namespace DEM
