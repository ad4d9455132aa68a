#include "GranOO/DEM/CoulombFriction.hpp"

#include "GranOO/DEM/ContactLaw.hpp"

#include <cmath>
#include <tuple>

namespace DEM {

namespace {

// The order of ContactUpdate's contact list: sphere pairs, then plane pairs, by (first, second).
auto Key(const ElementArrays& e, std::uint32_t first, std::uint32_t second) {
  return std::make_tuple(e.IsPlane(first), first, second);
}

// Velocity v + dt a of element i's material point at offset `arm` from its centre.
[[gnu::always_inline]] inline Eigen::Vector3d PointVelocity(const ElementArrays& e, std::uint32_t i, const Eigen::Vector3d& arm,
                              double dt) {
  const Eigen::Vector3d v = e.velocity.Get(i) + dt * e.acceleration.Get(i);
  const Eigen::Vector3d w = e.angularVelocity.Get(i) + dt * e.angularAcceleration.Get(i);
  return v + w.cross(arm);
}

} // namespace

void CoulombFriction::CarrySprings(const ElementArrays& e,
                                   const std::vector<std::uint32_t>& firstBefore,
                                   const std::vector<std::uint32_t>& secondBefore,
                                   const Vec3Array& shearBefore, ContactArrays& c) {
  c.shear.Resize(c.Size());
  c.tangentialForce.Resize(c.Size());
  std::size_t old = 0;
  for (std::size_t k = 0; k < c.Size(); ++k) {
    const auto key = Key(e, c.first[k], c.second[k]);
    while (old < firstBefore.size() && Key(e, firstBefore[old], secondBefore[old]) < key) ++old;
    const bool kept = old < firstBefore.size() && Key(e, firstBefore[old], secondBefore[old]) == key;
    c.shear.Set(k, kept ? shearBefore.Get(old) : Eigen::Vector3d::Zero());
  }
}

void CoulombFriction::Compute(const ElementArrays& e, ContactArrays& c,
                              const std::vector<double>& friction,
                              const std::vector<double>& damping, double stiffnessRatio, double dt,
                              std::size_t begin, std::size_t end) {
  for (std::size_t k = begin; k < end; ++k) {
    const double mu = friction[c.law[k]];
    if (!(mu > 0.)) {
      c.shear.Set(k, Eigen::Vector3d::Zero());
      c.tangentialForce.Set(k, Eigen::Vector3d::Zero());
      continue;
    }
    const std::uint32_t i = c.first[k], j = c.second[k];
    const Eigen::Vector3d n = c.normal.Get(k);
    const Eigen::Vector3d relative =
        PointVelocity(e, j, ArmOfSecond(e, c, k), dt) - PointVelocity(e, i, ArmOfFirst(e, c, k), dt);
    const Eigen::Vector3d sliding = relative - relative.dot(n) * n;
    Eigen::Vector3d xi = c.shear.Get(k);
    const double length = xi.norm();
    xi -= xi.dot(n) * n; // into the current tangent plane, its length kept
    if (const double turned = xi.norm(); turned > 0.) xi *= length / turned;
    xi += dt * sliding;
    const double stiffness = stiffnessRatio * c.tangent[k];
    const double viscosity = // eq 4.8's form on the tangential spring
        2. * damping[c.law[k]] *
        std::sqrt(stiffness * ContactLaw::ReducedMass(e.mass[i], e.mass[j]));
    Eigen::Vector3d force = -stiffness * xi - viscosity * sliding;
    const double limit = mu * std::max(0., c.normalForce[k]);
    if (const double magnitude = force.norm(); magnitude > limit) { // the contact slides
      force *= limit / magnitude;
      xi = stiffness > 0. ? Eigen::Vector3d(-(force + viscosity * sliding) / stiffness)
                          : Eigen::Vector3d::Zero();
    }
    c.shear.Set(k, xi);
    c.tangentialForce.Set(k, force);
  }
}

} // namespace DEM
