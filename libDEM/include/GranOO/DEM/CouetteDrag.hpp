#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <cstdint>
#include <vector>

namespace DEM {

// The viscous action of the lapping fluid (thesis §4.3.3, eqs 4.9-4.12): a plane Couette flow
// between the tool plane, moving at v_t in its own plane, and a fixed surface at height e_f
// above it. At height y above the tool the fluid moves at v_f = |v_t| (1 - y / e_f) t (t the
// tool's direction of motion; 0 above the film, |v_t| below the tool) and turns at
// w_f = k |v_t| / e_f about t x n (n the tool's normal; k = 1 is the thesis's full vorticity,
// k = 1/2 the rotation of a fluid element, docs/decisions.md). A sphere of radius R feels
//
//   f = c_f pi eta R (v_f - v) . t     along t          (eq 4.9, c_f = 8; Stokes: 6)
//   m = c_m pi eta R^3 (w_f - w) . b   about b = t x n  (eq 4.10, c_m = 8)
//
// only along those two axes, as the thesis applies them. v and w are the velocities predicted
// at the time of the forces, v + dt a (as for the contact damping, docs/decisions.md), so that
// the drag is integrated to second order.
struct CouetteDragOptions {
  double viscosity = 0.;       // eta, Pa s (> 0)
  double forceCoefficient = 8.;  // c_f: 8 in eq 4.9, 6 for Stokes's drag
  double torqueCoefficient = 8.; // c_m of eq 4.10
  double vorticityFactor = 1.;   // k
};

class CouetteDrag {
public:
  // The drag on `elements` of the flow that the plane element `tool` drives in a film of
  // thickness `film` (> 0), added to their forces and torques.
  static void Apply(DiscreteDomain& domain, const std::vector<std::uint32_t>& elements,
                    std::uint32_t tool, double film, const CouetteDragOptions& options);
};

} // namespace DEM
