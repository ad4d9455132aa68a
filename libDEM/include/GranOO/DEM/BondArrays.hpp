#pragma once

#include "GranOO/DEM/BondLawTable.hpp"
#include "GranOO/DEM/Vec3Array.hpp"

#include <cstdint>
#include <vector>

namespace DEM {

// State of every bond (structure of arrays). A bond ties elements first[b] and second[b] and
// carries the law laws.Get(law[b]) (id 0: Plain, no law), which owns the law's parameters.
// Rest geometry: axis1/reference1 in element 1's body frame, axis2/reference2 in element 2's
// (axis k points from element k towards the other end), restLength L0.
// Last response: force on element 1 (element 2 gets the opposite), torques on each end,
// axial force (tension positive), stressRatio (>= 1: the bond breaks; beams: sigma_I / sigma_f).
struct BondArrays {
  std::vector<std::uint32_t> first, second;
  std::vector<std::uint8_t> law;
  BondLawTable laws;
  Vec3Array axis1, axis2, reference1, reference2;
  std::vector<double> restLength;

  Vec3Array force1, torque1, torque2;
  std::vector<double> axialForce, stressRatio;

  std::vector<std::uint8_t> broken;
  std::vector<std::int64_t> brokenIteration; // -1 while intact
  std::vector<double> brokenTime;
  Vec3Array brokenPosition; // bond mid-point when it broke
  // Progressive rupture (thesis Fig 4.7): the centre distance at the break when the two
  // spheres overlapped then, else 0. Until they separate, their contact counts its overlap
  // from this length (zero force at the break); cleared once they no longer overlap.
  std::vector<double> releaseLength;

  std::size_t Size() const { return first.size(); }
  const std::string& LawName(std::size_t i) const { return laws.Name(law[i]); }
  // f(array) for every array of one entry per bond (each vector component apart; the laws'
  // columns are the laws'): their memory (StorageBytes). A new per-bond array joins this list.
  template <class F> void ForEachArray(F&& f) { Visit(*this, f); }
  template <class F> void ForEachArray(F&& f) const { Visit(*this, f); }

private:
  template <class Self, class F> static void Visit(Self& b, F& f) {
    f(b.first), f(b.second), f(b.law);
    for (auto* v : {&b.axis1, &b.axis2, &b.reference1, &b.reference2, &b.force1, &b.torque1,
                    &b.torque2, &b.brokenPosition})
      f(v->x), f(v->y), f(v->z);
    f(b.restLength), f(b.axialForce), f(b.stressRatio), f(b.broken), f(b.brokenIteration);
    f(b.brokenTime), f(b.releaseLength);
  }
};

} // namespace DEM
