#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

namespace DEM {

// Time integration of the elements, run after the forces and torques of step n are known.
//
// Translation (thesis eqs 2.1-2.3): a_n = f_n/m; v_n = v_{n-1} + dt/2 (a_{n-1} + a_n);
// x_{n+1} = x_n + dt v_n + dt^2/2 a_n. After the call the arrays hold x_{n+1}, v_n, a_n.
//
// Rotation of spheres (isotropic inertia, no gyroscopic term): the same kick-drift-kick on the
// global angular velocity, alpha_n = tau_n / I, omega_n = omega_{n-1} + dt/2 (alpha_{n-1} +
// alpha_n), and the orientation is advanced by the exact exponential map of the half-step
// velocity, q_{n+1} = exp(dt omega_{n+1/2} / 2) q_n, then renormalised. For a torque-free sphere
// omega stays constant and q turns at exactly |omega| per second with |q| = 1 (docs/decisions.md
// explains why this replaces the thesis's second-order scheme on q, eqs 2.4-2.6).
//
// Both also refresh the kinetic energy of step n (thesis eq D.8) in domain.energy.
struct VelocityVerlet {
  static void IntegrateLinear(DiscreteDomain& domain);
  static void IntegrateAngular(DiscreteDomain& domain);
};

} // namespace DEM
