// Coulomb friction with a tangential spring (DEM::CoulombFriction) against the closed forms of
// rigid-body mechanics.
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using DEM::ContactUpdate;
using DEM::DiscreteDomain;
using Eigen::Vector3d;

constexpr double R = 1e-3, Rho = 2500., K = 1e3, G = 9.81;

double Mass() { return Rho * 4. / 3. * M_PI * R * R * R; }

// A sphere resting (at its static overlap) on the plane y = 0 under gravity `g`, with velocity
// v0 along x.
DiscreteDomain OnAPlane(const Vector3d& g, double v0) {
  DiscreteDomain d;
  d.AddPlane(Vector3d::Zero(), Vector3d::UnitY());
  d.AddSphere(Vector3d(0, R - Mass() * -g.y() / K, 0), R, Rho);
  d.Elements().velocity.Set(1, Vector3d(v0, 0, 0));
  d.timeStep = 2. * M_PI * std::sqrt(Mass() / K) / 200.;
  return d;
}

void Step(DiscreteDomain& d, ContactUpdate& update, const Vector3d& g) {
  d.Elements().force.Fill(0.);
  d.Elements().torque.Fill(0.);
  d.Elements().force.Add(1, d.Elements().mass[1] * g);
  update.Apply(d);
  DEM::VelocityVerlet::IntegrateLinear(d);
  DEM::VelocityVerlet::IntegrateAngular(d);
}

ContactUpdate Frictional(double mu, double skin = 0.2) {
  DEM::ContactOptions options;
  options.dampingRatio = 0.3; // calms the normal bounce; the normal force stays m g
  options.friction = mu;
  options.skin = skin;
  return ContactUpdate("LinearSpring", {K}, options);
}

TEST(Friction, ASlidingSphereRollsAtFiveSeventhsOfItsSpeed) {
  // Kinetic friction mu m g decelerates the centre (v = v0 - mu g t) and spins the sphere up
  // (omega r = 5/2 mu g t) until they meet at t = 2 v0 / (7 mu g): it then rolls at 5/7 v0.
  const double mu = 0.3, v0 = 0.1, rolling = 2. * v0 / (7. * mu * G);
  const Vector3d g(0, -G, 0);
  DiscreteDomain d = OnAPlane(g, v0);
  ContactUpdate update = Frictional(mu);
  const long half = std::lround(0.5 * rolling / d.timeStep);
  for (long s = 0; s <= half; ++s) Step(d, update, g);
  const double t = half * d.timeStep; // the velocity after step s is that of time s dt
  EXPECT_NEAR(d.Elements().velocity.x[1], v0 - mu * G * t, 0.005 * v0);
  EXPECT_NEAR(-d.Elements().angularVelocity.z[1] * R, 2.5 * mu * G * t, 0.005 * v0);
  for (long s = half + 1; s <= 4 * half; ++s) Step(d, update, g);
  EXPECT_NEAR(d.Elements().velocity.x[1], 5. / 7. * v0, 0.005 * v0);
  EXPECT_NEAR(-d.Elements().angularVelocity.z[1] * R, 5. / 7. * v0, 0.005 * v0);
}

TEST(Friction, ABlockOnASlopeSticksIffTanThetaIsAtMostMu) {
  // A sphere that cannot turn (infinite inertia: a sliding block) under gravity tilted slowly
  // (over 40 normal periods) to theta, then held: it sticks when tan(theta) <= mu, creeping no
  // more than its spring's stretch m g / k_t, else slides on with a = g (sin(theta) -
  // mu cos(theta)) (measured over the last 10000 steps, within 1 %).
  const double mu = 0.4;
  for (const double ratio : {0.95, 1.05}) {
    const double theta = std::atan(ratio * mu);
    DiscreteDomain d = OnAPlane(Vector3d(0, -G, 0), 0.);
    d.Elements().inertia[1] = std::numeric_limits<double>::infinity();
    ContactUpdate update = Frictional(mu);
    const long ramp = 8000, hold = 10000;
    double start = 0.;
    for (long s = 0; s <= ramp + hold; ++s) {
      const double tilt = theta * std::min(1., double(s) / ramp);
      Step(d, update, G * Vector3d(std::sin(tilt), -std::cos(tilt), 0));
      if (s == ramp) start = d.Elements().velocity.x[1];
    }
    const double gained = d.Elements().velocity.x[1] - start;
    const double elapsed = hold * d.timeStep;
    if (ratio < 1.) {
      EXPECT_LT(std::abs(d.Elements().position.x[1]), Mass() * G / (2. / 7. * K));
      EXPECT_LT(std::abs(gained), 1e-3 * G * elapsed);
    } else {
      const double a = G * (std::sin(theta) - mu * std::cos(theta));
      EXPECT_NEAR(gained, a * elapsed, 0.01 * a * elapsed);
    }
  }
}

TEST(Friction, SpringsSurviveTheRebuildsOfTheVerletList) {
  // The same rolling sphere with a skin that forces a rebuild every few steps and with one that
  // never does: the springs are carried by pair, so the runs are identical.
  const Vector3d g(0, -G, 0);
  DiscreteDomain often = OnAPlane(g, 0.1), never = OnAPlane(g, 0.1);
  often.AddSphere(Vector3d(0.5, R, 0), R, Rho); // a second sphere, far away, that never moves
  never.AddSphere(Vector3d(0.5, R, 0), R, Rho);
  ContactUpdate a = Frictional(0.3, 1e-6), b = Frictional(0.3, 100.);
  for (int s = 0; s < 3000; ++s) {
    Step(often, a, g);
    Step(never, b, g);
  }
  EXPECT_GT(a.Rebuilds(), 100u);
  EXPECT_EQ(b.Rebuilds(), 1u);
  EXPECT_EQ(often.Elements().velocity.Get(1), never.Elements().velocity.Get(1));
  EXPECT_EQ(often.Elements().angularVelocity.Get(1), never.Elements().angularVelocity.Get(1));
  EXPECT_GT(often.Contacts().shear.Get(0).norm(), 0.);
}

TEST(Friction, ParametersAreChecked) {
  DEM::ContactOptions negative;
  negative.friction = -0.1;
  EXPECT_THROW(ContactUpdate("LinearSpring", {K}, negative), Util::Error);
  DEM::ContactOptions stiff;
  stiff.tangentialStiffness = 1.5;
  EXPECT_THROW(ContactUpdate("LinearSpring", {K}, stiff), Util::Error);
}

} // namespace

namespace {

TEST(Friction, AnObliqueSpinningImpactConservesAngularMomentum) {
  // Two unequal spheres, one spinning, meet off-centre (linear spring, damped, mu = 0.4):
  // friction turns and drags them, sticking or slipping, but being internal it conserves the
  // total linear momentum and the total angular momentum about any point, sum of I w + x m v
  // (the tangential forces act at one contact point, R - delta/2 from both centres, so their
  // torques balance their moments). Velocity Verlet keeps both exactly, to round-off (1e-11).
  DiscreteDomain d;
  d.AddSphere(Vector3d(0.1 * R, -0.2 * R, 0.3 * R), R, Rho);
  d.AddSphere(Vector3d(2.7 * R, 0.3 * R, 0.3 * R), 1.5 * R, Rho);
  d.Elements().angularVelocity.Set(0, Vector3d(30., -20., 50.));
  d.Elements().velocity.Set(0, Vector3d(0.1, 0.02, -0.01));
  d.Elements().velocity.Set(1, Vector3d(-0.1, -0.01, 0.03));
  d.timeStep = 2. * M_PI * std::sqrt(Mass() / K) / 400.;
  ContactUpdate update("LinearSpring", {K}, {0.1, false, true, 0.2, 0.4});
  const auto momentum = [&](bool angular) {
    const DEM::ElementArrays& e = d.Elements();
    Vector3d sum = Vector3d::Zero();
    for (std::uint32_t i = 0; i < 2; ++i)
      sum += angular ? Vector3d(e.inertia[i] * e.angularVelocity.Get(i) +
                                e.position.Get(i).cross(e.mass[i] * e.velocity.Get(i)))
                     : Vector3d(e.mass[i] * e.velocity.Get(i));
    return sum;
  };
  const Vector3d p0 = momentum(false), l0 = momentum(true);
  int touching = 0;
  for (int s = 0; s < 3000; ++s) {
    d.Elements().force.Fill(0.);
    d.Elements().torque.Fill(0.);
    update.Apply(d);
    touching += d.ContactCount() > 0 ? 1 : 0;
    DEM::VelocityVerlet::IntegrateLinear(d);
    DEM::VelocityVerlet::IntegrateAngular(d);
  }
  EXPECT_GT(touching, 50);
  EXPECT_EQ(d.ContactCount(), 0u); // apart again
  EXPECT_GT(d.Elements().angularVelocity.Get(1).norm(), 0.1); // friction spun the second one
  EXPECT_LT((momentum(false) - p0).norm(), 1e-11 * p0.norm());
  EXPECT_LT((momentum(true) - l0).norm(), 1e-11 * l0.norm());
}

} // namespace
