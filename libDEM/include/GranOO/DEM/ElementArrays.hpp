#pragma once

#include "GranOO/DEM/QuaternionArray.hpp"
#include "GranOO/DEM/Vec3Array.hpp"

#include <cstdint>
#include <vector>

namespace DEM {

// Shape of a discrete element. Spheres carry the bulk; a Plane element is a rigid flat body
// (the lapping tool of thesis ch.4) whose normal is its local x axis rotated by its orientation.
enum class ElementShape : std::uint8_t { Sphere = 0, Plane = 1 };

// State of every discrete element, one entry per element in each array (structure of arrays).
// Positions, velocities and forces are in the global frame; angular velocity too (thesis eq A.24).
struct ElementArrays {
  Vec3Array position;
  QuaternionArray orientation;
  Vec3Array velocity;
  Vec3Array angularVelocity;
  Vec3Array acceleration;        // last linear acceleration a_n (velocity Verlet, thesis eq 2.2)
  Vec3Array angularAcceleration; // last angular acceleration
  Vec3Array force;               // accumulators reset by ResetLoad every step
  Vec3Array torque;
  Vec3Array initialPosition; // reference for displacements and boundary conditions
  QuaternionArray initialOrientation;
  std::vector<double> radius;
  std::vector<double> density;
  std::vector<double> mass;
  std::vector<double> inertia; // scalar moment of inertia; sphere: 2/5 m r^2
  std::vector<std::uint16_t> material;
  std::vector<ElementShape> shape;

  std::size_t Size() const { return radius.size(); }
};

} // namespace DEM
