#pragma once

#include "GranOO/DEM/Material.hpp"
#include "GranOO/DEM/PeriodicBox.hpp"
#include "GranOO/DEM/QuaternionArray.hpp"
#include "GranOO/DEM/Vec3Array.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace DEM {

// Shape of a discrete element. Spheres carry the bulk; a Plane element is a rigid half-space
// (the lapping tool of thesis ch.4) bounded by the plane through its position whose outward
// normal is its local x axis rotated by its orientation. A plane's motion is imposed: it has
// radius 0 and infinite mass and inertia, so loads never move it; SetVelocity or a boundary
// condition moves it.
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
  std::vector<std::uint16_t> material; // 0: none; k > 0: materials[k - 1]
  std::vector<ElementShape> shape;
  std::vector<Material> materials; // the domain's materials (a table, not one per element)
  // The space the positions live in: pairs interact through their nearest image along its
  // periodic axes (DiscreteDomain::SetPeriodicity).
  PeriodicBox periodicity;

  std::size_t Size() const { return radius.size(); }
  // f(array) for every array of one entry per element (each component of a vector quantity
  // apart): what applies to all of them, their memory (StorageBytes). A new per-element array
  // joins this list.
  template <class F> void ForEachArray(F&& f) { Visit(*this, f); }
  template <class F> void ForEachArray(F&& f) const { Visit(*this, f); }
  // The vector from element i to the nearest image of element j.
  Eigen::Vector3d Separation(std::uint32_t i, std::uint32_t j) const {
    return periodicity.Separation(position.Get(i), position.Get(j));
  }
  // The material of element i; Util::Error naming the element when it has none.
  const Material& MaterialOf(std::uint32_t i) const;
  bool IsPlane(std::uint32_t i) const { return shape[i] == ElementShape::Plane; }
  // The outward unit normal of plane element i (its orientation applied to x).
  Eigen::Vector3d PlaneNormal(std::uint32_t i) const {
    return orientation.Get(i) * Eigen::Vector3d::UnitX();
  }

private:
  template <class Self, class F> static void Visit(Self& e, F& f) {
    for (auto* v : {&e.position, &e.velocity, &e.angularVelocity, &e.acceleration,
                    &e.angularAcceleration, &e.force, &e.torque, &e.initialPosition})
      f(v->x), f(v->y), f(v->z);
    for (auto* q : {&e.orientation, &e.initialOrientation}) f(q->w), f(q->x), f(q->y), f(q->z);
    f(e.radius), f(e.density), f(e.mass), f(e.inertia), f(e.material), f(e.shape);
  }
};

// Kinetic energy 1/2 m v^2 of one element (thesis eq D.8); 0 for an imposed-motion body
// (infinite mass), whose energy is not the system's.
inline double KineticEnergyOf(double mass, double squaredSpeed) {
  return mass < std::numeric_limits<double>::infinity() ? 0.5 * mass * squaredSpeed : 0.;
}

} // namespace DEM
