#pragma once

namespace DEM {

// What the contact passes read of an element, gathered once per step into one cache line:
// its velocity and angular velocity predicted at the time of the force, v + dt a and
// w + dt dw/dt (docs/decisions.md, "Damping"), its radius and its inverse mass (0 for a
// plane, whose mass is infinite).
struct alignas(64) ContactKinematics {
  double velocity[3], spin[3], radius, inverseMass;
};

} // namespace DEM
