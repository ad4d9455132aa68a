#pragma once

#include "GranOO/DEM/Vec3Array.hpp"

#include <cstdint>
#include <vector>

namespace DEM {

// Normal contact law between two unbonded (or debonded) elements.
enum class ContactKind : std::uint8_t { LinearSpring = 0, Hertz = 1 };

// The contacts found by the last detection (structure of arrays), rebuilt every detection:
// elements first/second overlap by `overlap` (> 0) along `normal` (unit, from first to second).
// `stiffness` is the law's constant: k [N/m] for LinearSpring, (4/3) E* sqrt(R*) [N/m^1.5]
// for Hertz (SPEC eqs 4.5-4.7 with the GAP-1 correction); `damping` a normal viscous
// coefficient [N s/m]. normalForce > 0 is repulsive.
struct ContactArrays {
  std::vector<std::uint32_t> first, second;
  std::vector<ContactKind> kind;
  std::vector<double> overlap, stiffness, damping, normalForce;
  Vec3Array normal;

  std::size_t Size() const { return first.size(); }
  void Clear() {
    first.clear(), second.clear(), kind.clear(), overlap.clear(), stiffness.clear();
    damping.clear(), normalForce.clear();
    normal.x.clear(), normal.y.clear(), normal.z.clear();
  }
};

} // namespace DEM
