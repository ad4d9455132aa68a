#pragma once

// An impact run shared by the contact tests: steps `d` (contacts by `update`, velocity Verlet)
// until its pair has touched and parted again.
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"

#include <algorithm>

namespace ContactTest {

struct Impact {
  double contactTime = 0., maxOverlap = 0., restitution = 0.;
};

// The time in contact and the largest overlap (restitution left to the caller); d ends in
// the state after the pair has parted.
inline Impact RunImpact(DEM::ContactUpdate& update, DEM::DiscreteDomain& d) {
  Impact out;
  int inContact = 0;
  bool touched = false;
  for (int s = 0; s < 1000000; ++s) {
    d.Elements().force.Fill(0.);
    update.Apply(d);
    const bool touching = d.ContactCount() > 0;
    if (touching) out.maxOverlap = std::max(out.maxOverlap, d.Contacts().overlap[0]);
    inContact += touching ? 1 : 0;
    if (touched && !touching) break;
    touched = touched || touching;
    DEM::VelocityVerlet::IntegrateLinear(d);
  }
  out.contactTime = inContact * d.timeStep;
  return out;
}

} // namespace ContactTest
