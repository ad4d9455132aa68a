#include "GranOO/DEM/VelocityVerlet.hpp"

#include "GranOO/DEM/ParallelSum.hpp"
#include "GranOO/DEM/RotationMath.hpp"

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
    return 0.5 * m[i] * v2; // eq D.8, translation
  });
  domain.linearAccelerationKnown = true;
}

void VelocityVerlet::IntegrateAngular(DiscreteDomain& domain) {
  ElementArrays& e = domain.Elements();
  const double dt = domain.timeStep;
  const double kick = domain.angularAccelerationKnown ? 0.5 * dt : 0.;
  domain.energy.kineticAngular = ParallelSum(static_cast<long>(e.Size()), [&](long i) {
    const Eigen::Vector3d alpha = e.torque.Get(i) / e.inertia[i];
    const Eigen::Vector3d omega =
        e.angularVelocity.Get(i) + kick * (e.angularAcceleration.Get(i) + alpha);
    const Eigen::Vector3d omegaHalf = omega + 0.5 * dt * alpha;
    const Eigen::Quaterniond turn = RotationMath::FromRotationVector(dt * omegaHalf);
    e.orientation.Set(i, (turn * e.orientation.Get(i)).normalized());
    e.angularVelocity.Set(i, omega);
    e.angularAcceleration.Set(i, alpha);
    return 0.5 * e.inertia[i] * omega.squaredNorm(); // eq D.8, rotation
  });
  domain.angularAccelerationKnown = true;
}

} // namespace DEM
