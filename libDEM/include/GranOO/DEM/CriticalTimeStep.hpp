#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

namespace DEM {

// Time-step bounds of a bonded domain.
struct CriticalTimeStep {
  // Thesis eq 4.13, t_os = min_i sqrt(M_i / K_i), per element over its translational and
  // rotational degrees of freedom: K_i sums, over the element's intact bonds, the stiffest of
  // the axial (ES/L) and clamped transverse (12EI/L^3) stiffnesses, and the rotational K_i the
  // stiffest of bending (4EI/L) and torsion (GIo/L); contacts add their normal stiffness
  // (linear k, or the Hertz tangent at the current overlap). ComputeOptimalTimeStep multiplies it by its
  // Ratio (the 1/k of eq 4.13, k >= 2 pi). Elements without bonds are ignored; a domain with no
  // stiffness at all gives +infinity.
  static double Compute(DiscreteDomain& domain);
  // Eq 4.13 as the thesis words it (§4.3.4, GAP-21): t_os = min over the elastic interactions
  // of sqrt(M / K), M = m1 m2 / (m1 + m2) the pair's equivalent mass (I1 I2 / (I1 + I2) for the
  // rotational stiffness) and K the interaction's own stiffness, the same stiffnesses as
  // Compute's. An element with several interactions is stiffer than any one of them, so this
  // is larger than Compute's (about 3x on a packing of coordination 6.7): compare its step
  // with EstimateStabilityLimit.
  static double PerInteraction(DiscreteDomain& domain);

  // The actual stability limit of velocity Verlet, 2 / omega_max, where omega_max is the
  // highest natural frequency of the bonded domain linearised about its current state,
  // estimated by power iteration on M^-1/2 K M^-1/2 (each product is one evaluation of the bond
  // forces on a perturbed copy). The Rayleigh quotient approaches omega_max^2 from below, so the
  // estimate is an upper bound of the limit, tight to a few percent after ~100 iterations.
  struct Stability {
    double maxFrequency = 0.; // rad/s
    double criticalStep = 0.; // s
  };
  static Stability EstimateStabilityLimit(const DiscreteDomain& domain, int iterations = 100);
};

} // namespace DEM
