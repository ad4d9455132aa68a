#pragma once

#include "GranOO/DEM/ContactArrays.hpp"
#include "GranOO/DEM/ContactKinematics.hpp"
#include "GranOO/DEM/ContactLoad.hpp"
#include "GranOO/DEM/ElementArrays.hpp"

#include <cmath>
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
  // One contact's friction in plain scalars, so that a loop over contacts vectorises: n the
  // normal, v the relative velocity of the second element's contact point to the first's, s
  // the spring (in, then out), f the force on the second element (out), dt the step.
  struct Lane {
    double nx, ny, nz, vx, vy, vz, sx, sy, sz, stiffness, viscosity, limit, dt;
    double fx, fy, fz;
  };
  [[gnu::always_inline]] static inline void Slide(Lane& l);
  // The friction of the plane pairs [begin, end) of the contact list whose row has
  // friction[row] > 0 (damping ratio damping[row]) into ContactArrays::tangentialForce (zero
  // for the others), their springs updated, the forces and torques added to load;
  // `kinematics` per element (ContactKinematics). The sphere pairs get theirs in the contact
  // law's pass (ContactLawBase).
  static void ComputePlanePairs(const ElementArrays& e, const ContactKinematics* kinematics,
                                ContactArrays& contacts, const std::vector<double>& friction,
                                const std::vector<double>& damping, double stiffnessRatio,
                                double dt, std::size_t begin, std::size_t end,
                                ContactLoad* load);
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

void CoulombFriction::Slide(Lane& l) {
  const double vn = l.vx * l.nx + l.vy * l.ny + l.vz * l.nz;
  const double tx = l.vx - vn * l.nx, ty = l.vy - vn * l.ny, tz = l.vz - vn * l.nz; // sliding
  // The spring into the current tangent plane, its length kept, then stretched by v_t dt.
  const double length2 = l.sx * l.sx + l.sy * l.sy + l.sz * l.sz;
  const double sn = l.sx * l.nx + l.sy * l.ny + l.sz * l.nz;
  double px = l.sx - sn * l.nx, py = l.sy - sn * l.ny, pz = l.sz - sn * l.nz;
  const double turned2 = px * px + py * py + pz * pz;
  const double keep = turned2 > 0. ? std::sqrt(length2 / turned2) : 0.;
  px *= keep, py *= keep, pz *= keep;
  px += l.dt * tx, py += l.dt * ty, pz += l.dt * tz;
  double fx = -l.stiffness * px - l.viscosity * tx, fy = -l.stiffness * py - l.viscosity * ty,
         fz = -l.stiffness * pz - l.viscosity * tz;
  const double magnitude2 = fx * fx + fy * fy + fz * fz;
  const bool slides = magnitude2 > l.limit * l.limit;
  const double cut = slides ? l.limit / std::sqrt(magnitude2) : 1.;
  fx *= cut, fy *= cut, fz *= cut;
  // Sliding: the spring that gives the cut force, xi = -(F + c v_t) / k.
  const double inverse = l.stiffness > 0. ? 1. / l.stiffness : 0.;
  l.sx = slides ? -(fx + l.viscosity * tx) * inverse : px;
  l.sy = slides ? -(fy + l.viscosity * ty) * inverse : py;
  l.sz = slides ? -(fz + l.viscosity * tz) * inverse : pz;
  l.fx = fx, l.fy = fy, l.fz = fz;
}

} // namespace DEM
