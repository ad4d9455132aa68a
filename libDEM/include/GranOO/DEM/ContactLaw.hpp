#pragma once

#include <cmath>

namespace DEM {

// Normal contact laws, pure functions of the overlap delta > 0 and its rate (SPEC §7.4).
struct ContactLaw {
  // Effective modulus of two elastic bodies: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (the
  // standard Hertz form; SPEC eq 4.6 prints its inverse, GAP-1).
  static double EffectiveModulus(double e1, double nu1, double e2, double nu2) {
    return 1. / ((1. - nu1 * nu1) / e1 + (1. - nu2 * nu2) / e2);
  }
  // Effective radius: 1/R* = 1/R1 + 1/R2 (a plane has R = infinity: R* = R1).
  static double EffectiveRadius(double r1, double r2) { return r1 * r2 / (r1 + r2); }
  // Hertz constant (4/3) E* sqrt(R*): F = HertzConstant * delta^1.5.
  static double HertzConstant(double effectiveModulus, double effectiveRadius) {
    return 4. / 3. * effectiveModulus * std::sqrt(effectiveRadius);
  }
  static double LinearForce(double k, double delta) { return k * delta; }
  static double HertzForce(double constant, double delta) { return constant * delta * std::sqrt(delta); }
  // Tangent stiffness dF/d(delta), for the time step: 3/2 constant sqrt(delta).
  static double HertzStiffness(double constant, double delta) {
    return 1.5 * constant * std::sqrt(delta);
  }
};

} // namespace DEM
