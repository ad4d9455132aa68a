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

void VelocityVerlet::IntegrateAngular(DiscreteDomain& domain) {
  ElementArrays& e = domain.Elements();
  const double dt = domain.timeStep;
  const double kick = domain.angularAccelerationKnown ? 0.5 * dt : 0.;
  double* const w[3] = {e.angularVelocity.x.data(), e.angularVelocity.y.data(),
                        e.angularVelocity.z.data()};
  double* const al[3] = {e.angularAcceleration.x.data(), e.angularAcceleration.y.data(),
                         e.angularAcceleration.z.data()};
  const double* const tq[3] = {e.torque.x.data(), e.torque.y.data(), e.torque.z.data()};
  double* const qw = e.orientation.w.data();
  double* const qx = e.orientation.x.data();
  double* const qy = e.orientation.y.data();
  double* const qz = e.orientation.z.data();
  const double* const inertia = e.inertia.data();
  domain.energy.kineticAngular = ParallelSum(static_cast<long>(e.Size()), [&](long i) {
    double omega[3], half[3];
    const double inverseInertia = 1. / inertia[i];
    for (int c = 0; c < 3; ++c) {
      const double alpha = tq[c][i] * inverseInertia;
      omega[c] = w[c][i] + kick * (al[c][i] + alpha);
      half[c] = omega[c] + 0.5 * dt * alpha; // omega_{n+1/2}
      w[c][i] = omega[c];
      al[c][i] = alpha;
    }
    // q_{n+1} = exp(dt omega_{n+1/2} / 2) q_n (RotationMath::FromRotationVector, inlined so
    // the loop stays branch-light).
    const Eigen::Quaterniond turn =
        RotationMath::FromRotationVector(dt * Eigen::Vector3d(half[0], half[1], half[2]));
    const double tw = turn.w(), tx = turn.x(), ty = turn.y(), tz = turn.z();
    const double w0 = qw[i], x0 = qx[i], y0 = qy[i], z0 = qz[i];
    double nw = tw * w0 - tx * x0 - ty * y0 - tz * z0; // Hamilton product, thesis eq A.4
    double nx = tw * x0 + tx * w0 + ty * z0 - tz * y0;
    double ny = tw * y0 - tx * z0 + ty * w0 + tz * x0;
    double nz = tw * z0 + tx * y0 - ty * x0 + tz * w0;
    // The product of two unit quaternions is one to rounding: then one Newton step for
    // 1/sqrt(norm2) from 1 (error 3/8 (norm2 - 1)^2) is exact to double precision, without
    // the divider.
    const double norm2 = nw * nw + nx * nx + ny * ny + nz * nz;
    const double inverseNorm =
        std::abs(norm2 - 1.) < 1e-8 ? 1.5 - 0.5 * norm2 : 1. / std::sqrt(norm2);
    qw[i] = nw * inverseNorm, qx[i] = nx * inverseNorm, qy[i] = ny * inverseNorm;
    qz[i] = nz * inverseNorm;
    return KineticEnergyOf(inertia[i],
                           omega[0] * omega[0] + omega[1] * omega[1] + omega[2] * omega[2]);
  });
  domain.angularAccelerationKnown = true;
}

} // namespace DEM
