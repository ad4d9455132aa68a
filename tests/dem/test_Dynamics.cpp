// Time integration on hard cases: conservation of energy by an undamped bonded sample, exact
// free rotation of a torque-free sphere (thesis §2.1, Appendix A; issue item 2 and 9d).
#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"

#include "CubicSample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using DEM::DiscreteDomain;
using Eigen::Quaterniond;
using Eigen::Vector3d;

void Step(DiscreteDomain& d) {
  d.Elements().force.Fill(0.);
  d.Elements().torque.Fill(0.);
  DEM::BondUpdate::Apply(d, {true, false});
  DEM::VelocityVerlet::IntegrateLinear(d);
  DEM::VelocityVerlet::IntegrateAngular(d);
  d.time += d.timeStep;
  ++d.iteration;
}

// The 10 x 10 x 10 disordered cubic sample with beams and random velocities.
DiscreteDomain RandomlyMovingSample(unsigned seed) {
  DiscreteDomain d = DisorderedCubicSample(10, seed);
  for (std::uint32_t b = 0; b < d.BondCount(); ++b) d.MakeBeam(b, 7e10, 0.3, 0.6, 1e300);
  return d;
}

double TotalEnergy(const DiscreteDomain& d) { return d.energy.Kinetic() + d.energy.Strain(); }

TEST(Dynamics, UndampedBondedSampleConservesEnergyOverHundredThousandSteps) {
  DiscreteDomain d = RandomlyMovingSample(5);
  ASSERT_EQ(d.ElementCount(), 1000u);
  d.timeStep = 0.14 * DEM::CriticalTimeStep::Compute(d); // ComputeOptimalTimeStep's default ratio
  // The sample starts with all its energy kinetic; while it spreads into strain (equipartition,
  // a few hundred steps) the energy measured at whole steps shifts once by O((w dt)^2), the gap
  // between the measured and the shadow energy that velocity Verlet conserves. The reference is
  // therefore taken after 2000 steps; what follows must neither drift nor oscillate beyond 1e-4.
  for (int s = 0; s < 2000; ++s) Step(d);
  const double reference = TotalEnergy(d);
  double worst = 0.;
  for (int s = 2000; s < 100000; ++s) {
    Step(d);
    worst = std::max(worst, std::abs(TotalEnergy(d) - reference));
  }
  EXPECT_LT(worst / reference, 1e-4);
  std::printf("relative energy error over 1e5 steps: %.3g\n", worst / reference);
}

TEST(Dynamics, TorqueFreeSphereTurnsAtConstantRateWithUnitQuaternion) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), 1e-3, 2500.);
  const Vector3d omega(3., -1., 2.);
  d.Elements().angularVelocity.Set(0, omega);
  d.timeStep = 1e-3;
  const int steps = 100000;
  for (int s = 0; s < steps; ++s) {
    d.Elements().torque.Fill(0.);
    DEM::VelocityVerlet::IntegrateAngular(d);
  }
  // Exact solution: q(t) = exp(t omega / 2), here after 100 s, ~590 turns.
  const double t = steps * d.timeStep;
  const Quaterniond exact(Eigen::AngleAxisd(omega.norm() * t, omega.normalized()));
  const Quaterniond q = d.Elements().orientation.Get(0);
  EXPECT_NEAR(q.norm(), 1., 1e-14);
  EXPECT_EQ(d.Elements().angularVelocity.Get(0), omega); // bit-for-bit constant
  // Accumulated round-off of 1e5 compositions: ~1e5 * 1e-16 per step, allow 1e-10.
  EXPECT_LT(std::abs(std::abs(q.dot(exact)) - 1.), 1e-10);
  EXPECT_LT(q.angularDistance(exact), 1e-9);
}

TEST(Dynamics, AnOrientationOffUnitIsRenormalisedByOneStep) {
  // Both renormalisations: one Newton step near 1 (|q|^2 - 1 < 1e-8), the exact one further.
  for (const double off : {1e-10, 3e-9, 1e-6, 0.2}) {
    DiscreteDomain d;
    d.AddSphere(Vector3d::Zero(), 1e-3, 2500.);
    const double c = 0.5 * (1. + off); // a unit quaternion scaled by 1 + off
    d.Elements().orientation.Set(0, Quaterniond(c, c, -c, c));
    d.Elements().angularVelocity.Set(0, Vector3d(2., 0., 1.));
    d.timeStep = 1e-4;
    d.Elements().torque.Fill(0.);
    DEM::VelocityVerlet::IntegrateAngular(d);
    EXPECT_NEAR(d.Elements().orientation.Get(0).norm(), 1., 2e-16) << off;
  }
}

TEST(Dynamics, ConstantTorqueGivesUniformAngularAcceleration) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), 1e-3, 2500.);
  const double inertia = d.Elements().inertia[0];
  const Vector3d torque(0., 0., 1e-9);
  d.timeStep = 1e-4;
  const int steps = 1000;
  for (int s = 0; s <= steps; ++s) {
    d.Elements().torque.Set(0, torque);
    DEM::VelocityVerlet::IntegrateAngular(d);
  }
  // omega(t) = tau t / I after the (steps)th completed step; angle = tau t^2 / (2 I) at t+dt.
  const double t = steps * d.timeStep;
  EXPECT_NEAR(d.Elements().angularVelocity.z[0], torque.z() * t / inertia, 1e-12 * torque.z() * t / inertia);
  const double tNext = t + d.timeStep;
  const double angle = 2. * std::atan2(d.Elements().orientation.z[0], d.Elements().orientation.w[0]);
  EXPECT_NEAR(angle, torque.z() * tNext * tNext / (2. * inertia), 1e-9 * angle);
}

TEST(Dynamics, ConstantForceGivesUniformAcceleration) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), 1e-3, 2500.);
  const double m = d.Elements().mass[0];
  d.timeStep = 1e-4;
  const int steps = 1000;
  for (int s = 0; s <= steps; ++s) {
    d.Elements().force.Set(0, Vector3d(m, 0., 0.)); // a = 1 m/s^2
    DEM::VelocityVerlet::IntegrateLinear(d);
  }
  // Velocity Verlet is exact for constant acceleration: v(t) = t, x(t + dt) = (t + dt)^2 / 2.
  const double t = steps * d.timeStep;
  EXPECT_NEAR(d.Elements().velocity.x[0], t, 1e-12);
  EXPECT_NEAR(d.Elements().position.x[0], 0.5 * (t + d.timeStep) * (t + d.timeStep), 1e-12);
}

} // namespace

namespace {

TEST(Dynamics, StabilityLimitOfATwoMassSpringIsTwoOverOmega) {
  // Two equal masses on a spring: omega_max = sqrt(2 k / m) (the relative mode).
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), 1e-3, 2500.);
  d.AddSphere(Vector3d(2e-3, 0, 0), 1e-3, 2500.);
  const double k = 1e5;
  d.MakeSpring(d.AddBond(0, 1), k);
  const auto s = DEM::CriticalTimeStep::EstimateStabilityLimit(d, 50);
  const double omega = std::sqrt(2. * k / d.Elements().mass[0]);
  EXPECT_NEAR(s.maxFrequency, omega, 1e-4 * omega);
  EXPECT_NEAR(s.criticalStep, 2. / omega, 1e-4 * 2. / omega);
}

TEST(Dynamics, PerInteractionStepOfEq413UsesThePairsEquivalentMass) {
  // Masses m and 2m on a spring k, then a third sphere on a stiffer spring 4k with the first:
  // the per-interaction t_os is min(sqrt(M/K)) over the springs, M = m1 m2 / (m1 + m2); the
  // per-element one sums the first sphere's springs, sqrt(m / 5k).
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), 1e-3, 2500.);
  d.AddSphere(Vector3d(2e-3, 0, 0), 1e-3 * std::cbrt(2.), 2500.);
  d.AddSphere(Vector3d(-2e-3, 0, 0), 1e-3, 2500.);
  const double k = 1e5, m = d.Elements().mass[0];
  d.MakeSpring(d.AddBond(0, 1), k);
  d.MakeSpring(d.AddBond(0, 2), 4. * k);
  const double expected = std::min(std::sqrt(m * 2. * m / (3. * m) / k), std::sqrt(0.5 * m / (4. * k)));
  EXPECT_NEAR(DEM::CriticalTimeStep::PerInteraction(d), expected, 1e-12 * expected);
  EXPECT_NEAR(DEM::CriticalTimeStep::Compute(d), std::sqrt(m / (5. * k)), 1e-12 * expected);
}

TEST(Dynamics, BeyondTheStabilityLimitTheSampleBlowsUpAndBelowItDoesNot) {
  for (double factor : {0.9, 1.1}) {
    DiscreteDomain d = RandomlyMovingSample(8);
    const auto s = DEM::CriticalTimeStep::EstimateStabilityLimit(d, 100);
    d.timeStep = factor * s.criticalStep;
    Step(d);
    const double start = TotalEnergy(d);
    for (int i = 0; i < 1000; ++i) Step(d);
    const double growth = TotalEnergy(d) / start; // NaN once it has blown up
    if (factor < 1.) EXPECT_LT(growth, 2.) << "stable below the limit";
    else EXPECT_FALSE(growth < 1e3) << "unstable above the limit";
    std::printf("dt = %.2f x limit: limit / t_os = %.3f (per interaction, eq 4.13 as worded: "
                "%.3f), energy growth %.3g\n", factor,
                s.criticalStep / DEM::CriticalTimeStep::Compute(d),
                s.criticalStep / DEM::CriticalTimeStep::PerInteraction(d), growth);
  }
}

} // namespace
