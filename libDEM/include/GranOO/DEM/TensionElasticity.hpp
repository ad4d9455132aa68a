#pragma once

#include "GranOO/DEM/TensionSpecimen.hpp"

namespace DEM {

// Macroscopic Young's modulus and Poisson's ratio of a tension test along X (thesis §3.4.1) from
// the equivalent specimen of the reference (L0, S0, lateral size 2 R0) and current (L, 2 R)
// positions:
//
//   E_M = (F / S0) (L0 / dL)                        (eq 3.11; cylinder: S0 = pi R0^2)
//   nu_M = -(dR / R0) (L0 / dL)                     (eq 3.12)
//
// For a box, R is half the mean of its two lateral sizes. Both are NaN when dL = 0.
struct TensionElasticity {
  double youngModulus = 0., poissonRatio = 0.;
  double l0 = 0., r0 = 0., dl = 0., dr = 0.;

  static TensionElasticity Measure(const TensionSpecimen& initial,
                                   const TensionSpecimen& current, double force);
};

} // namespace DEM
