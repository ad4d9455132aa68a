#pragma once

#include "GranOO/DEM/ContactArrays.hpp"
#include "GranOO/DEM/ElementArrays.hpp"

#include <cstdint>
#include <vector>

namespace DEM {

// Coulomb friction with a tangential spring (the Cundall-Strack model that Yade, LIGGGHTS and
// PFC use; the thesis has none: its contacts are frictionless). Each contact carries the
// elongation xi of a spring in its tangent plane (ContactArrays::shear) for as long as the
// pair stays in contact. Every step xi is turned into the current tangent plane (its length
// kept) and grows by the tangential relative velocity v_t at the contact point times dt; the
// force on the second element (its opposite on the first) is F_t = -k_t xi - c_t v_t, with
// k_t = ratio * dF_n/d(delta) (ContactArrays::tangent) and c_t = 2 alpha sqrt(k_t M), the
// contact's damping of eq 4.8 applied to the spring. Where |F_t| would exceed mu F_n the
// contact slides: F_t is cut to mu F_n and xi set to match it. The force acts at the contact
// point, at R - delta/2 from each centre, so it also turns the elements. docs/decisions.md,
// "Friction".
class CoulombFriction {
public:
  // Carries into the contacts [begin, end) the springs of the last step's contacts that are
  // still in contact (same pair; both lists in ContactUpdate's order: sphere pairs then plane
  // pairs, each sorted by (first, second)); new contacts start unstretched. Blocks run in
  // parallel (each finds its start in the last list by a binary search).
  static void CarrySprings(const ElementArrays& e, const std::vector<std::uint32_t>& firstBefore,
                           const std::vector<std::uint32_t>& secondBefore,
                           const Vec3Array& shearBefore, ContactArrays& contacts,
                           std::size_t begin, std::size_t end);
  // The friction of the contacts [begin, end) whose row has friction[row] > 0 (damping ratio
  // damping[row]) into ContactArrays::tangentialForce (on the second element; zero for the
  // others), their springs updated. Velocities are predicted at the time of the force,
  // v + dt a. Reads the elements, writes only those contacts.
  static void Compute(const ElementArrays& e, ContactArrays& contacts,
                      const std::vector<double>& friction, const std::vector<double>& damping,
                      double stiffnessRatio, double dt, std::size_t begin, std::size_t end);
  // Where contact k's tangential force acts, from the first and the second element's centre.
  static Eigen::Vector3d ArmOfSecond(const ElementArrays& e, const ContactArrays& c,
                                     std::size_t k) {
    return -(e.radius[c.second[k]] - 0.5 * c.overlap[k]) * c.normal.Get(k);
  }
  static Eigen::Vector3d ArmOfFirst(const ElementArrays& e, const ContactArrays& c,
                                    std::size_t k) {
    const std::uint32_t i = c.first[k], j = c.second[k];
    if (e.IsPlane(i)) return e.Separation(i, j) + ArmOfSecond(e, c, k);
    return (e.radius[i] - 0.5 * c.overlap[k]) * c.normal.Get(k);
  }
};

} // namespace DEM
