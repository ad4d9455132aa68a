#pragma once

#include "GranOO/DEM/EquivalentCylinder.hpp"

namespace DEM {

// Macroscopic Young's modulus and Poisson's ratio of a tension test along X (thesis §3.4.1) from
// the equivalent cylinder of the reference (L0, R0) and current (L, R) positions:
//
//   E_M = (F / S0) (L0 / dL),   S0 = pi R0^2        (eq 3.11)
//   nu_M = -(dR / R0) (L0 / dL)                     (eq 3.12)
//
// Both are NaN when dL = 0.
struct TensionElasticity {
  double youngModulus = 0., poissonRatio = 0.;
  double l0 = 0., r0 = 0., dl = 0., dr = 0.;

  static TensionElasticity Measure(const EquivalentCylinder& initial,
                                   const EquivalentCylinder& current, double force);
};

} // namespace DEM
