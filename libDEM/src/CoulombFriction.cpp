#include "GranOO/DEM/CoulombFriction.hpp"

#include "GranOO/DEM/ContactLaw.hpp"

#include <cmath>
#include <utility>

namespace DEM {

namespace {

// The order of ContactUpdate's contact list: sphere pairs, then plane pairs, by (first, second).
using Order = std::pair<std::uint8_t, std::uint64_t>;
Order Key(const ElementArrays& e, std::uint32_t first, std::uint32_t second) {
  return {e.IsPlane(first) ? 1 : 0, std::uint64_t(first) << 32 | second};
}
constexpr Order End{2, 0}; // after every key

// The predicted velocity of an element's material point at offset `arm` from its centre.
Eigen::Vector3d PointVelocity(const ContactKinematics& element, const Eigen::Vector3d& arm) {
  const Eigen::Map<const Eigen::Vector3d> v(element.velocity), w(element.spin);
  return v + w.cross(arm);
}

} // namespace

void CoulombFriction::CarrySprings(const ElementArrays& e,
                                   const std::vector<std::uint32_t>& firstBefore,
                                   const std::vector<std::uint32_t>& secondBefore,
                                   const Vec3Array& shearBefore, ContactArrays& c,
                                   std::size_t begin, std::size_t end) {
  if (begin >= end) return;
  // The first old contact not before the block's first key (a binary search), then a merge.
  const Order start = Key(e, c.first[begin], c.second[begin]);
  std::size_t lo = 0, hi = firstBefore.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (Key(e, firstBefore[mid], secondBefore[mid]) < start) lo = mid + 1;
    else hi = mid;
  }
  std::size_t old = lo;
  Order oldKey = old < firstBefore.size() ? Key(e, firstBefore[old], secondBefore[old]) : End;
  for (std::size_t k = begin; k < end; ++k) {
    const Order key = Key(e, c.first[k], c.second[k]);
    while (oldKey < key) {
      ++old;
      oldKey = old < firstBefore.size() ? Key(e, firstBefore[old], secondBefore[old]) : End;
    }
    c.shear.Set(k, oldKey == key ? shearBefore.Get(old) : Eigen::Vector3d::Zero());
  }
}

void CoulombFriction::ComputePlanePairs(const ElementArrays& e,
                                        const ContactKinematics* kinematics, ContactArrays& c,
                                        const std::vector<double>& friction,
                                        const std::vector<double>& damping,
                                        double stiffnessRatio, double dt, std::size_t begin,
                                        std::size_t end, ContactLoad* load) {
  const auto add = [](ContactLoad& to, const Eigen::Vector3d& force,
                      const Eigen::Vector3d& torque) {
    for (int d = 0; d < 3; ++d) to.force[d] += force[d], to.torque[d] += torque[d];
  };
  for (std::size_t k = begin; k < end; ++k) {
    const double m = friction[c.law[k]];
    const std::uint32_t i = c.first[k], j = c.second[k];
    const Eigen::Vector3d n = c.normal.Get(k);
    const Eigen::Vector3d relative = PointVelocity(kinematics[j], ArmOfSecond(e, c, k)) -
                                     PointVelocity(kinematics[i], ArmOfFirst(e, c, k));
    Lane l;
    l.nx = n.x(), l.ny = n.y(), l.nz = n.z();
    l.vx = relative.x(), l.vy = relative.y(), l.vz = relative.z(), l.dt = dt;
    l.sx = c.shear.x[k], l.sy = c.shear.y[k], l.sz = c.shear.z[k];
    l.stiffness = stiffnessRatio * c.tangent[k];
    l.viscosity = 2. * damping[c.law[k]] *
                  std::sqrt(l.stiffness * ContactLaw::ReducedMass(e.mass[i], e.mass[j]));
    l.limit = m * std::max(0., c.normalForce[k]);
    Slide(l);
    const double on = m > 0. ? 1. : 0.;
    c.shear.Set(k, on * Eigen::Vector3d(l.sx, l.sy, l.sz));
    const Eigen::Vector3d tangential = on * Eigen::Vector3d(l.fx, l.fy, l.fz);
    c.tangentialForce.Set(k, tangential);
    add(load[i], -tangential, ArmOfFirst(e, c, k).cross(-tangential));
    add(load[j], tangential, ArmOfSecond(e, c, k).cross(tangential));
  }
}

} // namespace DEM
