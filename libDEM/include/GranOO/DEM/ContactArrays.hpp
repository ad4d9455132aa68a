#pragma once

#include "GranOO/DEM/Vec3Array.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace DEM {

// The contacts found by the last detection (structure of arrays), rebuilt every detection:
// elements first/second overlap by `overlap` (> 0) along `normal` (unit, from first to second),
// under the contact law lawNames[law] (ContactLaw, registered by name; `law` is the row of the
// pair-law table that chose it, so two rows may name one law). `stiffness` is the
// law's constant for the pair (LinearSpring: k [N/m]; Hertz: (4/3) E* sqrt(R*) [N/m^1.5]),
// `damping` the viscous coefficient of eq 4.8 at the last evaluation [N s/m], `tangent` the law's dF/d(overlap) at the
// last evaluation [N/m] (for the time step). normalForce > 0 is repulsive (a damped contact may attract as it opens,
// unless its update limits the force).
struct ContactArrays {
  std::vector<std::uint32_t> first, second;
  std::vector<std::uint8_t> law;
  std::vector<double> overlap, stiffness, damping, normalForce, tangent;
  Vec3Array normal;
  // Friction (CoulombFriction): the tangential spring's elongation [m], carried while the pair
  // stays in contact, and the tangential force on the second element [N]; zero without it.
  Vec3Array shear, tangentialForce;
  std::vector<std::string> lawNames; // kept by Clear

  std::size_t Size() const { return first.size(); }
  void Clear() {
    first.clear(), second.clear(), law.clear(), overlap.clear(), stiffness.clear();
    damping.clear(), normalForce.clear(), tangent.clear();
    for (Vec3Array* a : {&normal, &shear, &tangentialForce}) a->Resize(0);
  }
};

} // namespace DEM
