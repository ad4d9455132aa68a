// The beam law against closed-form Euler-Bernoulli cantilever solutions, its equilibrium, its
// conservativeness and its invariance under rigid motion (thesis §3.1-3.2, Appendix C; issue
// "rotations done right", docs/decisions.md, Beam bond).
#include "GranOO/DEM/BeamLaw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using DEM::BeamLaw;
using DEM::BeamResponse;
using DEM::BeamRest;
using DEM::BeamStiffness;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double E = 1e9, Nu = 0.3, Radius = 0.005, L = 0.1;

// A bond along x from the origin, built as DiscreteDomain::AddBond does for identity
// orientations: axis1 = +x, axis2 = -x, reference = z.
BeamRest RestAlongX() {
  return {Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitZ(), Vector3d::UnitZ(), L};
}

BeamStiffness Stiffness() { return BeamStiffness::From(E, Nu, Radius, L, 1e300); }

BeamResponse At(const Vector3d& p2, const Quaterniond& q2) {
  return BeamLaw::Evaluate(Vector3d::Zero(), Quaterniond::Identity(), p2, q2, RestAlongX(),
                           Stiffness());
}

Quaterniond Turn(const Vector3d& rotationVector) {
  return Quaterniond(Eigen::AngleAxisd(rotationVector.norm(), rotationVector.normalized()));
}

double EI() { return E * M_PI * std::pow(Radius, 4) / 4.; }
double ES() { return E * M_PI * Radius * Radius; }
double GIo() { return E / (2. * (1. + Nu)) * M_PI * std::pow(Radius, 4) / 2.; }

// A transverse tip deflection also lengthens the chord to sqrt(L^2 + d^2): the second-order
// axial force E S (sqrt(L^2 + d^2) - L) / L that linear beam theory leaves out.
double ChordStretchForce(double deflection) {
  return ES() * (std::sqrt(L * L + deflection * deflection) - L) / L;
}

// In each cantilever case, element 1 is clamped and element 2 is placed where beam theory puts
// the free end under a load; the beam's action on element 2 must then balance that load. The
// tolerance 1e-6 (relative to the load) covers the geometric non-linearity at these tiny loads.
constexpr double Tol = 1e-6;

TEST(BeamLaw, AxialForceGivesFLOverES) {
  const double F = 10.;
  const BeamResponse r = At(Vector3d(L + F * L / ES(), 0, 0), Quaterniond::Identity());
  const Vector3d onTip = -r.force1;
  EXPECT_NEAR(onTip.x(), -F, Tol * F);
  EXPECT_NEAR(onTip.y(), 0., Tol * F);
  EXPECT_NEAR(r.torque2.norm(), 0., Tol * F * L);
}

TEST(BeamLaw, TransverseForceGivesCantileverDeflectionAndSlope) {
  const double F = 1e-3;
  const double deflection = F * L * L * L / (3. * EI()); // F L^3 / (3 E I)
  const double slope = F * L * L / (2. * EI());          // F L^2 / (2 E I)
  const BeamResponse r = At(Vector3d(L, deflection, 0), Turn(Vector3d(0, 0, slope)));
  const Vector3d onTip = -r.force1;
  EXPECT_NEAR(onTip.y(), -F, Tol * F);
  // Along x only second-order terms remain: the chord stretch and the transverse force tilted
  // with the chord by deflection/L.
  EXPECT_LE(std::abs(onTip.x()), 1.01 * (ChordStretchForce(deflection) + F * deflection / L));
  EXPECT_NEAR(r.torque2.norm(), 0., Tol * F * L);
}

TEST(BeamLaw, BendingMomentGivesMLOverEI) {
  const double M = 1e-4;
  const double rotation = M * L / EI();              // M L / (E I)
  const double deflection = M * L * L / (2. * EI()); // M L^2 / (2 E I)
  const BeamResponse r = At(Vector3d(L, 0, -deflection), Turn(Vector3d(0, rotation, 0)));
  EXPECT_NEAR(r.torque2.y(), -M, Tol * M);
  EXPECT_NEAR(r.torque2.z(), 0., Tol * M);
  EXPECT_NEAR(-r.force1.x(), -ChordStretchForce(deflection), Tol * M / L);
  EXPECT_NEAR(r.force1.z(), 0., Tol * M / L);
}

TEST(BeamLaw, TorqueGivesTLOverGIo) {
  const double T = 1e-4;
  const double twist = T * L / GIo(); // T L / (G Io)
  const BeamResponse r = At(Vector3d(L, 0, 0), Turn(Vector3d(twist, 0, 0)));
  EXPECT_NEAR(r.torque2.x(), -T, Tol * T);
  EXPECT_NEAR(r.torque1.x(), T, Tol * T);
  EXPECT_NEAR(r.force1.norm(), 0., Tol * T / L);
}

struct Pair {
  Vector3d p1, p2;
  Quaterniond q1, q2;
};

Pair RandomDeformedPair(std::mt19937& rng, double size) {
  std::uniform_real_distribution<double> u(-size, size);
  auto small = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  return {small() * L, Vector3d(L, 0, 0) + small() * L, Turn(small()), Turn(small())};
}

BeamResponse Evaluate(const Pair& p) {
  return BeamLaw::Evaluate(p.p1, p.q1, p.p2, p.q2, RestAlongX(), Stiffness());
}

TEST(BeamLaw, ForcesAndMomentsBalanceExactly) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Pair p = RandomDeformedPair(rng, 1e-2);
    const BeamResponse r = Evaluate(p);
    // Moments about element 1's centre: T1 + T2 + (p2 - p1) x F2 = 0 with F2 = -F1.
    const Vector3d moment = r.torque1 + r.torque2 + (p.p2 - p.p1).cross(-r.force1);
    const double scale = r.torque1.norm() + r.torque2.norm() + L * r.force1.norm();
    EXPECT_LT(moment.norm(), 1e-12 * scale) << "trial " << trial;
  }
}

double Energy(const Pair& p) {
  const BeamLaw::Energy e = BeamLaw::StrainEnergy(Evaluate(p), Stiffness());
  return e.tension + e.bending + e.torsion;
}

TEST(BeamLaw, ReactionsAreMinusTheEnergyGradient) {
  // Conservative law: the action on element 2 is -dE/dx2 and -dE/dtheta2. Central differences
  // with h = 1e-9 L (truncation ~h^2, round-off ~1e-16 E/h). A torque pairs with the rotation
  // vector relative to the chord only to first order (dtheta = dphi + O(theta dphi)), so the
  // match is to O(theta): 1e-3 relative at deformations of 1e-4.
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Pair p = RandomDeformedPair(rng, 1e-4);
    const BeamResponse r = Evaluate(p);
    const double h = 1e-9 * L, ht = 1e-9;
    for (int k = 0; k < 3; ++k) {
      Pair plus = p, minus = p;
      plus.p2[k] += h;
      minus.p2[k] -= h;
      const double gradient = (Energy(plus) - Energy(minus)) / (2. * h);
      EXPECT_NEAR(-r.force1[k], -gradient, 1e-3 * r.force1.norm()) << "force " << k;
      plus = p, minus = p;
      plus.q2 = Turn(Vector3d::Unit(k) * ht) * p.q2;
      minus.q2 = Turn(-Vector3d::Unit(k) * ht) * p.q2;
      const double torqueGradient = (Energy(plus) - Energy(minus)) / (2. * ht);
      EXPECT_NEAR(r.torque2[k], -torqueGradient, 1e-3 * r.torque2.norm()) << "torque " << k;
    }
  }
}

// Reference magnitude: the axial force of a 1e-3 strain.
double StrainForce() { return ES() * 1e-3; }

TEST(BeamLaw, RigidMotionOfARestingPairProducesNoLoad) {
  const Vector3d axes[] = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(),
                           Vector3d(1, 2, 3).normalized(), Vector3d(-0.3, 0.1, 0.9).normalized()};
  const double angles[] = {M_PI / 2., M_PI, 2. * M_PI, 1.234, 3.0};
  const Vector3d shift(0.3, -2., 5.);
  for (const Vector3d& axis : axes)
    for (double angle : angles) {
      const Quaterniond R(Eigen::AngleAxisd(angle, axis));
      const BeamResponse r =
          BeamLaw::Evaluate(shift, R, shift + R * Vector3d(L, 0, 0), R, RestAlongX(), Stiffness());
      EXPECT_LT(r.force1.norm(), 1e-9 * StrainForce()) << angle;
      EXPECT_LT(r.torque1.norm(), 1e-9 * StrainForce() * L) << angle;
      EXPECT_LT(r.torque2.norm(), 1e-9 * StrainForce() * L) << angle;
    }
}

TEST(BeamLaw, RigidMotionOfADeformedPairRotatesItsResponse) {
  // Objectivity: moving a deformed pair rigidly by R rotates every reaction by R.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (int trial = 0; trial < 50; ++trial) {
    const Pair p = RandomDeformedPair(rng, 1e-3);
    const Quaterniond R(
        Eigen::AngleAxisd(M_PI * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized()));
    const Vector3d shift(u(rng), u(rng), u(rng));
    const Pair moved{R * p.p1 + shift, R * p.p2 + shift, R * p.q1, R * p.q2};
    const BeamResponse a = Evaluate(p), b = Evaluate(moved);
    EXPECT_LT((R * a.force1 - b.force1).norm(), 1e-9 * StrainForce());
    EXPECT_LT((R * a.torque1 - b.torque1).norm(), 1e-9 * StrainForce() * L);
    EXPECT_LT((R * a.torque2 - b.torque2).norm(), 1e-9 * StrainForce() * L);
  }
}

TEST(BeamLaw, PrincipalStressOfPureTensionAndPureTorsion) {
  const double strain = 1e-4;
  BeamResponse tension = At(Vector3d(L * (1 + strain), 0, 0), Quaterniond::Identity());
  EXPECT_NEAR(tension.principalStress, E * strain, 1e-9 * E * strain); // sigma = E eps
  const double twist = 1e-4;
  BeamResponse torsion = At(Vector3d(L, 0, 0), Turn(Vector3d(twist, 0, 0)));
  const double tau = GIo() * twist / L * Radius / (M_PI * std::pow(Radius, 4) / 2.); // T r / Io
  EXPECT_NEAR(torsion.principalStress, tau, 1e-9 * tau); // sigma_I = tau in pure shear
}

TEST(BeamLaw, PrincipalStressOfPureBendingUsesTheMidSpanMoment) {
  // Pure bending: end rotations -phi and +phi about z. Constant moment M = E I (2 phi) / L,
  // extreme fibre stress M r / I (GAP-7: the mid-span moment, not the literal sum of the ends;
  // docs/decisions.md, Failure criterion).
  const double phi = 1e-4;
  const BeamResponse r =
      BeamLaw::Evaluate(Vector3d::Zero(), Turn(Vector3d(0, 0, -phi)), Vector3d(L, 0, 0),
                        Turn(Vector3d(0, 0, phi)), RestAlongX(), Stiffness());
  const double sigma = E * 2. * phi / L * Radius;
  EXPECT_NEAR(r.principalStress, sigma, 1e-6 * sigma);
}

// Element 2 moved across the bond by delta, neither element turned: double curvature, the
// moment 6 E I delta / L^2 at the ends with opposite signs, 0 at mid-span (clamped-clamped
// beam, Euler-Bernoulli). BendingSection reads it at the middle (0), at the sections a quarter
// of the length from the ends (0.5: half the end moment) or at the ends (1).
TEST(BeamLaw, BendingSectionReadsTheMomentAlongTheSpan) {
  const double delta = 1e-6 * L;
  const double endStress = 6. * E * Radius * delta / (L * L); // (6 E I delta / L^2) r / I
  const auto stress = [&](double section) {
    return BeamLaw::Evaluate(Vector3d::Zero(), Quaterniond::Identity(), Vector3d(L, delta, 0),
                             Quaterniond::Identity(), RestAlongX(),
                             BeamStiffness::From(E, Nu, Radius, L, 1e300, section))
        .principalStress;
  };
  // The chord's stretch, delta^2 / (2 L), adds E delta^2 / (2 L^2): 1e-6 of the end stress.
  EXPECT_LT(stress(0.), 1e-5 * endStress);
  EXPECT_NEAR(stress(0.5), 0.5 * endStress, 1e-5 * endStress);
  EXPECT_NEAR(stress(1.), endStress, 1e-5 * endStress);
  // Pure bending (single curvature): the moment is the same on every section.
  const double phi = 1e-4, sigma = E * 2. * phi / L * Radius;
  for (const double section : {0., 0.5, 1.}) {
    const BeamResponse r = BeamLaw::Evaluate(
        Vector3d::Zero(), Turn(Vector3d(0, 0, -phi)), Vector3d(L, 0, 0), Turn(Vector3d(0, 0, phi)),
        RestAlongX(), BeamStiffness::From(E, Nu, Radius, L, 1e300, section));
    EXPECT_NEAR(r.principalStress, sigma, 1e-6 * sigma) << "section " << section;
  }
}

} // namespace
