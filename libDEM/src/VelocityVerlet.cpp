#include "GranOO/DEM/VelocityVerlet.hpp"

#include "GranOO/DEM/ParallelSum.hpp"
#include "GranOO/DEM/RotationMath.hpp"

#include <cmath>

namespace DEM {

void VelocityVerlet::IntegrateLinear(DiscreteDomain& domain) {
  ElementArrays& e = domain.Elements();
  const double dt = domain.timeStep;
  // On the first step the stored velocity is the initial v_0 itself: no half kick.
  const double kick = domain.linearAccelerationKnown ? 0.5 * dt : 0.;
  double* const x[3] = {e.position.x.data(), e.position.y.data(), e.position.z.data()};
  double* const v[3] = {e.velocity.x.data(), e.velocity.y.data(), e.velocity.z.data()};
  double* const a[3] = {e.acceleration.x.data(), e.acceleration.y.data(), e.acceleration.z.data()};
  const double* const f[3] = {e.force.x.data(), e.force.y.data(), e.force.z.data()};
  const double* const m = e.mass.data();
  domain.energy.kineticLinear = ParallelSum(static_cast<long>(e.Size()), [&](long i) {
    const double invMass = 1. / m[i];
    double v2 = 0.;
    for (int c = 0; c < 3; ++c) {
      const double accel = f[c][i] * invMass;              // eq 2.1
      const double vel = v[c][i] + kick * (a[c][i] + accel); // eq 2.2
      x[c][i] += dt * vel + 0.5 * dt * dt * accel;         // eq 2.3
      v[c][i] = vel;
      a[c][i] = accel;
      v2 += vel * vel;
    }
    return KineticEnergyOf(m[i], v2); // eq D.8, translation
  });
  domain.linearAccelerationKnown = true;
}

namespace {

// q <- t q (the Hamilton product, thesis eq A.4), normalised.
__attribute__((always_inline)) inline void Rotate(double tw, double tx, double ty, double tz,
                                                  double& qw, double& qx, double& qy,
                                                  double& qz) {
  const double w0 = qw, x0 = qx, y0 = qy, z0 = qz;
  const double nw = tw * w0 - tx * x0 - ty * y0 - tz * z0;
  const double nx = tw * x0 + tx * w0 + ty * z0 - tz * y0;
  const double ny = tw * y0 - tx * z0 + ty * w0 + tz * x0;
  const double nz = tw * z0 + tx * y0 - ty * x0 + tz * w0;
  // The product of two unit quaternions is one to rounding: then one Newton step for
  // 1/sqrt(norm2) from 1 (error 3/8 (norm2 - 1)^2) is exact to double precision, without
  // the divider.
  const double norm2 = nw * nw + nx * nx + ny * ny + nz * nz;
  const double inverseNorm =
      std::abs(norm2 - 1.) < 1e-8 ? 1.5 - 0.5 * norm2 : 1. / std::sqrt(norm2);
  qw = nw * inverseNorm, qx = nx * inverseNorm, qy = ny * inverseNorm, qz = nz * inverseNorm;
}

// Half the angle of the rotation vector r: RotationMath::FromRotationVector takes its series
// below 1e-3, the branch a vectorised loop can take (the other calls cos and sin).
__attribute__((always_inline)) inline double HalfAngle(double rx, double ry, double rz) {
  return 0.5 * std::sqrt(rx * rx + ry * ry + rz * rz);
}

// The arrays of the angular step, restrict-qualified for vectorisation.
struct AngularColumns {
  double* __restrict wx, * __restrict wy, * __restrict wz; // omega
  double* __restrict ax, * __restrict ay, * __restrict az; // alpha
  const double* __restrict tx, * __restrict ty, * __restrict tz;
  double* __restrict qw, * __restrict qx, * __restrict qy, * __restrict qz;
  const double* __restrict inertia;
  double dt, kick;
};

// q_{n+1} = exp(dt omega_{n+1/2} / 2) q_n (RotationMath::FromRotationVector) on [begin, end):
// one vectorised loop updates the velocities and the orientations whose half-angle takes
// FromRotationVector's series (below 1e-3 per step: nearly always), a scalar loop the others
// through FromRotationVector itself, then the block's kinetic energy in order (the sum of
// ParallelBlockSum's order). `columns` by value: the loop's stores cannot alias its pointers,
// which then stay in registers (read through a reference, a vectorised loop gathers through
// them).
double AngularBlock(const AngularColumns columns, long begin, long end) {
  const AngularColumns c = columns;
  const double dt = c.dt, kick = c.kick;
  long large = 0;
#pragma omp simd reduction(+ : large)
  for (long i = begin; i < end; ++i) {
    const double inverseInertia = 1. / c.inertia[i];
    const double alx = c.tx[i] * inverseInertia, aly = c.ty[i] * inverseInertia,
                 alz = c.tz[i] * inverseInertia;
    c.wx[i] += kick * (c.ax[i] + alx), c.wy[i] += kick * (c.ay[i] + aly);
    c.wz[i] += kick * (c.az[i] + alz);
    c.ax[i] = alx, c.ay[i] = aly, c.az[i] = alz;
    // dt omega_{n+1/2}
    const double rx = dt * (c.wx[i] + 0.5 * dt * alx), ry = dt * (c.wy[i] + 0.5 * dt * aly),
                 rz = dt * (c.wz[i] + 0.5 * dt * alz);
    const double h = HalfAngle(rx, ry, rz), h2 = h * h;
    const double cosine = 1. - h2 * (0.5 - h2 * (1. / 24. - h2 / 720.));
    const double sincHalf = 0.5 * (1. - h2 * (1. / 6. - h2 * (1. / 120. - h2 / 5040.)));
    double w = c.qw[i], x = c.qx[i], y = c.qy[i], z = c.qz[i];
    Rotate(cosine, sincHalf * rx, sincHalf * ry, sincHalf * rz, w, x, y, z);
    const bool series = h < 1e-3;
    if (series) c.qw[i] = w, c.qx[i] = x, c.qy[i] = y, c.qz[i] = z;
    large += series ? 0 : 1;
  }
  for (long i = begin; i < end && large > 0; ++i) {
    const Eigen::Vector3d r(dt * (c.wx[i] + 0.5 * dt * c.ax[i]),
                            dt * (c.wy[i] + 0.5 * dt * c.ay[i]),
                            dt * (c.wz[i] + 0.5 * dt * c.az[i]));
    if (HalfAngle(r.x(), r.y(), r.z()) < 1e-3) continue;
    const Eigen::Quaterniond t = RotationMath::FromRotationVector(r);
    Rotate(t.w(), t.x(), t.y(), t.z(), c.qw[i], c.qx[i], c.qy[i], c.qz[i]);
  }
  double energy = 0.;
  for (long i = begin; i < end; ++i)
    energy += KineticEnergyOf(c.inertia[i],
                              c.wx[i] * c.wx[i] + c.wy[i] * c.wy[i] + c.wz[i] * c.wz[i]);
  return energy;
}

} // namespace

void VelocityVerlet::IntegrateAngular(DiscreteDomain& domain) {
  ElementArrays& e = domain.Elements();
  const double dt = domain.timeStep;
  const AngularColumns c = {
      e.angularVelocity.x.data(), e.angularVelocity.y.data(), e.angularVelocity.z.data(),
      e.angularAcceleration.x.data(), e.angularAcceleration.y.data(),
      e.angularAcceleration.z.data(), e.torque.x.data(), e.torque.y.data(), e.torque.z.data(),
      e.orientation.w.data(), e.orientation.x.data(), e.orientation.y.data(),
      e.orientation.z.data(), e.inertia.data(), dt,
      domain.angularAccelerationKnown ? 0.5 * dt : 0.};
  domain.energy.kineticAngular = ParallelBlockSum(
      static_cast<long>(e.Size()), [c](long begin, long end) { return AngularBlock(c, begin, end); });
  domain.angularAccelerationKnown = true;
}

} // namespace DEM
