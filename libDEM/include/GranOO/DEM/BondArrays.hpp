#pragma once

#include "GranOO/DEM/BondKind.hpp"
#include "GranOO/DEM/Vec3Array.hpp"

#include <cstdint>
#include <vector>

namespace DEM {

// State of every bond (structure of arrays). A bond ties elements first[b] and second[b].
// Rest geometry: axis1/reference1 in element 1's body frame, axis2/reference2 in element 2's
// (axis k points from element k towards the other end), restLength L0.
// Law parameters: Beam uses youngModulus, poissonRatio, beamRadius, failureStress and the
// derived stiffnesses axial (ES/L0), bending (2EI/L0), shear (6EI/L0^2), torsion (GIo/L0);
// Spring uses axial only (its stiffness).
// Last response: force on element 1 (element 2 gets the opposite), torques on each end,
// axial force (tension positive), stressRatio = sigma_I / sigma_f.
struct BondArrays {
  std::vector<std::uint32_t> first, second;
  std::vector<BondKind> kind;
  Vec3Array axis1, axis2, reference1, reference2;
  std::vector<double> restLength;

  std::vector<double> youngModulus, poissonRatio, beamRadius, failureStress;
  std::vector<double> axial, bending, shear, torsion;

  Vec3Array force1, torque1, torque2;
  std::vector<double> axialForce, stressRatio;

  std::vector<std::uint8_t> broken;
  std::vector<std::int64_t> brokenIteration; // -1 while intact
  std::vector<double> brokenTime;
  Vec3Array brokenPosition; // bond mid-point when it broke

  std::size_t Size() const { return first.size(); }
};

} // namespace DEM
