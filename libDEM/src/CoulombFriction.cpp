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

namespace {

// One contact's friction (the class comment), in plain scalars so that the loop over the
// sphere pairs vectorises: (vx..) the relative velocity at the contact point, n the normal,
// (sx..) the spring in, then out, (fx..) the force out, dt the step.
struct FrictionLane {
  double nx, ny, nz, vx, vy, vz, sx, sy, sz, stiffness, viscosity, limit, dt;
  double fx, fy, fz;
};

[[gnu::always_inline]] inline void Slide(FrictionLane& l) {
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

} // namespace

void CoulombFriction::Compute(const ElementArrays& e, ContactArrays& c,
                              const std::vector<double>& friction,
                              const std::vector<double>& damping, double stiffnessRatio, double dt,
                              std::size_t begin, std::size_t end) {
  // Sphere pairs come first in the contact list; a plane's lever arm is not a radius, and its
  // pairs go through the scalar form below.
  std::size_t spheres = begin;
  while (spheres < end && !e.IsPlane(c.first[spheres])) ++spheres;
  const std::uint32_t* __restrict first = c.first.data();
  const std::uint32_t* __restrict second = c.second.data();
  const std::uint8_t* __restrict law = c.law.data();
  const double *__restrict nx = c.normal.x.data(), *__restrict ny = c.normal.y.data(),
               *__restrict nz = c.normal.z.data();
  double *__restrict sx = c.shear.x.data(), *__restrict sy = c.shear.y.data(),
         *__restrict sz = c.shear.z.data();
  double *__restrict fx = c.tangentialForce.x.data(), *__restrict fy = c.tangentialForce.y.data(),
         *__restrict fz = c.tangentialForce.z.data();
  const double *__restrict overlap = c.overlap.data(), *__restrict tangent = c.tangent.data(),
               *__restrict normalForce = c.normalForce.data();
  const double *__restrict radius = e.radius.data(), *__restrict mass = e.mass.data();
  const double *__restrict vx = e.velocity.x.data(), *__restrict vy = e.velocity.y.data(),
               *__restrict vz = e.velocity.z.data();
  const double *__restrict ax = e.acceleration.x.data(), *__restrict ay = e.acceleration.y.data(),
               *__restrict az = e.acceleration.z.data();
  const double *__restrict wx = e.angularVelocity.x.data(),
               *__restrict wy = e.angularVelocity.y.data(),
               *__restrict wz = e.angularVelocity.z.data();
  const double *__restrict bx = e.angularAcceleration.x.data(),
               *__restrict by = e.angularAcceleration.y.data(),
               *__restrict bz = e.angularAcceleration.z.data();
  const double* __restrict mu = friction.data();
  const double* __restrict alpha = damping.data();
#pragma omp simd
  for (std::size_t k = begin; k < spheres; ++k) {
    const std::uint32_t i = first[k], j = second[k];
    const double m = mu[law[k]];
    const double n[3] = {nx[k], ny[k], nz[k]};
    // Lever arms: the contact point at R - delta/2 from each centre, along +n from the first.
    const double ai = radius[i] - 0.5 * overlap[k], aj = -(radius[j] - 0.5 * overlap[k]);
    // Angular velocities predicted at the time of the force, v + dt a.
    const double wix = wx[i] + dt * bx[i], wiy = wy[i] + dt * by[i], wiz = wz[i] + dt * bz[i];
    const double wjx = wx[j] + dt * bx[j], wjy = wy[j] + dt * by[j], wjz = wz[j] + dt * bz[j];
    FrictionLane l;
    l.nx = n[0], l.ny = n[1], l.nz = n[2];
    // v_j + w_j x (aj n) - v_i - w_i x (ai n).
    l.vx = (vx[j] + dt * ax[j]) - (vx[i] + dt * ax[i]) + aj * (wjy * n[2] - wjz * n[1]) -
           ai * (wiy * n[2] - wiz * n[1]);
    l.vy = (vy[j] + dt * ay[j]) - (vy[i] + dt * ay[i]) + aj * (wjz * n[0] - wjx * n[2]) -
           ai * (wiz * n[0] - wix * n[2]);
    l.vz = (vz[j] + dt * az[j]) - (vz[i] + dt * az[i]) + aj * (wjx * n[1] - wjy * n[0]) -
           ai * (wix * n[1] - wiy * n[0]);
    l.dt = dt;
    l.sx = sx[k], l.sy = sy[k], l.sz = sz[k];
    l.stiffness = stiffnessRatio * tangent[k];
    const double mi = mass[i], mj = mass[j]; // spheres: finite masses
    l.viscosity = 2. * alpha[law[k]] * std::sqrt(l.stiffness * mi * mj / (mi + mj));
    l.limit = m * std::max(0., normalForce[k]);
    Slide(l);
    const double on = m > 0. ? 1. : 0.; // a row without friction: no spring, no force
    sx[k] = on * l.sx, sy[k] = on * l.sy, sz[k] = on * l.sz;
    fx[k] = on * l.fx, fy[k] = on * l.fy, fz[k] = on * l.fz;
  }
  for (std::size_t k = spheres; k < end; ++k) { // plane pairs
    const double m = friction[c.law[k]];
    const std::uint32_t i = c.first[k], j = c.second[k];
    const Eigen::Vector3d n = c.normal.Get(k);
    const Eigen::Vector3d relative =
        PointVelocity(e, j, ArmOfSecond(e, c, k), dt) - PointVelocity(e, i, ArmOfFirst(e, c, k), dt);
    FrictionLane l;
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
    c.tangentialForce.Set(k, on * Eigen::Vector3d(l.fx, l.fy, l.fz));
  }
}

} // namespace DEM
