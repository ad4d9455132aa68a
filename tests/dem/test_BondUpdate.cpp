// The vectorised bond pass against the scalar reference law, the gather onto elements, failure,
// and rigid motions of a whole bonded sample.
#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using DEM::BondUpdate;
using DEM::DiscreteDomain;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double R = 1e-3, Rho = 2500., E = 7e10, Nu = 0.25, RadiusRatio = 0.6;

// A small cubic lattice of touching spheres with a beam between nearest neighbours.
DiscreteDomain Lattice(int n) {
  DiscreteDomain d;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) d.AddSphere(2. * R * Vector3d(i, j, k), R, Rho);
  for (std::uint32_t a = 0; a < d.ElementCount(); ++a)
    for (std::uint32_t b = a + 1; b < d.ElementCount(); ++b)
      if ((d.Elements().position.Get(a) - d.Elements().position.Get(b)).norm() < 2.01 * R)
        d.MakeBeam(d.AddBond(a, b), E, Nu, RadiusRatio, 1e300);
  return d;
}

Quaterniond Turn(const Vector3d& v) {
  return v.norm() == 0. ? Quaterniond::Identity()
                        : Quaterniond(Eigen::AngleAxisd(v.norm(), v.normalized()));
}

void Perturb(DiscreteDomain& d, double positionScale, double angleScale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) {
    d.Elements().position.Add(i, positionScale * R * Vector3d(u(rng), u(rng), u(rng)));
    d.Elements().orientation.Set(i, Turn(angleScale * Vector3d(u(rng), u(rng), u(rng))) *
                                        d.Elements().orientation.Get(i));
  }
}

void ExpectMatchesReferenceLaw(DiscreteDomain& d) {
  BondUpdate::Apply(d, {true, false});
  const auto& e = d.Elements();
  const auto& b = d.Bonds();
  double tension = 0., bending = 0., torsion = 0.;
  for (std::uint32_t i = 0; i < b.Size(); ++i) {
    const DEM::BeamRest rest{b.axis1.Get(i), b.axis2.Get(i), b.reference1.Get(i),
                             b.reference2.Get(i), b.restLength[i]};
    const auto k = DEM::BeamStiffness::From(
        E, Nu, d.FindBondLaw<DEM::BeamLaw>()->Column(DEM::BeamLaw::Radius)[i], b.restLength[i],
        1e300);
    const auto r = DEM::BeamLaw::Evaluate(e.position.Get(b.first[i]), e.orientation.Get(b.first[i]),
                                          e.position.Get(b.second[i]),
                                          e.orientation.Get(b.second[i]), rest, k);
    // Same formulas, different evaluation order and series vs atan2: agreement to 1e-12, plus
    // the axial stiffness times a few ulps of the length (the cancellation in L - L0).
    const double lengthUlps = 10. * k.axial * b.restLength[i] * 2.2e-16;
    const double fTol = 1e-12 * r.force1.norm() + lengthUlps;
    const double tTol = 1e-12 * (r.torque1.norm() + r.torque2.norm()) + lengthUlps * b.restLength[i];
    EXPECT_LT((b.force1.Get(i) - r.force1).norm(), fTol) << "bond " << i;
    EXPECT_LT((b.torque1.Get(i) - r.torque1).norm(), tTol) << "bond " << i;
    EXPECT_LT((b.torque2.Get(i) - r.torque2).norm(), tTol) << "bond " << i;
    const auto en = DEM::BeamLaw::StrainEnergy(r, k);
    tension += en.tension, bending += en.bending, torsion += en.torsion;
  }
  EXPECT_NEAR(d.energy.tension, tension, 1e-12 * tension);
  EXPECT_NEAR(d.energy.bending, bending, 1e-12 * bending);
  EXPECT_NEAR(d.energy.torsion, torsion, 1e-12 * torsion);
}

TEST(BondUpdate, VectorisedPassMatchesTheReferenceLawForSmallRotations) {
  DiscreteDomain d = Lattice(4);
  Perturb(d, 1e-4, 1e-4, 1);
  ExpectMatchesReferenceLaw(d);
}

TEST(BondUpdate, LargeRotationsFallBackToTheExactLaw) {
  DiscreteDomain d = Lattice(3);
  Perturb(d, 1e-2, 0.3, 2); // rotations of ~0.3 rad: outside the kernel's series range
  ExpectMatchesReferenceLaw(d);
}

TEST(BondUpdate, MixedLawsEachBondFollowsItsOwnLaw) {
  // Every third bond a spring, one plain: the beam pass masks its stores (not every bond is a
  // beam) and must leave the other laws' slots alone; each bond matches its law's exact form.
  DiscreteDomain d = Lattice(4);
  for (std::uint32_t b = 0; b < d.BondCount(); b += 3) d.MakeSpring(b, 1e5);
  const std::uint32_t untied = 1;
  d.SetBondLaw(untied, "Plain", {}); // a bare tie: no law, no response
  Perturb(d, 1e-3, 1e-3, 4);
  d.Bonds().force1.Fill(7.); // what a stale slot would show
  d.Bonds().torque1.Fill(7.);
  d.Bonds().torque2.Fill(7.);
  BondUpdate::Apply(d, {});
  const auto& e = d.Elements();
  const auto& b = d.Bonds();
  std::size_t springs = 0;
  for (std::uint32_t i = 0; i < b.Size(); ++i) {
    if (i == untied) {
      EXPECT_EQ(b.force1.Get(i), Vector3d::Constant(7.)); // untouched
      continue;
    }
    const std::uint32_t i1 = b.first[i], i2 = b.second[i];
    const DEM::BondResponse r = b.laws.Get(b.law[i]).Evaluate(
        b, i, e.position.Get(i1), e.orientation.Get(i1), e.position.Get(i2), e.orientation.Get(i2));
    const double scale = r.force1.norm() + 1e-300;
    EXPECT_LT((b.force1.Get(i) - r.force1).norm(), 1e-12 * scale + 1e-9) << "bond " << i;
    EXPECT_LT((b.torque1.Get(i) - r.torque1).norm(), 1e-12 * scale * R + 1e-12) << "bond " << i;
    springs += b.LawName(i) == "Spring";
    if (b.LawName(i) == "Spring") {
      EXPECT_EQ(b.torque1.Get(i), Vector3d::Zero());
      EXPECT_EQ(b.torque2.Get(i), Vector3d::Zero());
    }
  }
  EXPECT_GT(springs, 10u);
}

TEST(BondUpdate, GatherAppliesEachBondToBothEndsAndConservesMomentum) {
  DiscreteDomain d = Lattice(3);
  Perturb(d, 1e-4, 1e-4, 3);
  BondUpdate::Apply(d, {});
  const auto& e = d.Elements();
  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  double scale = 0.;
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) {
    force += e.force.Get(i);
    moment += e.torque.Get(i) + e.position.Get(i).cross(e.force.Get(i));
    scale += e.force.Get(i).norm();
  }
  // Internal forces: zero resultant and zero moment about the origin, to round-off.
  EXPECT_LT(force.norm(), 1e-12 * scale);
  EXPECT_LT(moment.norm(), 1e-12 * scale * 6. * R);
  // Element 0 receives exactly what its bonds say.
  Vector3d f0 = Vector3d::Zero();
  for (std::uint32_t b = 0; b < d.BondCount(); ++b) {
    if (d.Bonds().first[b] == 0) f0 += d.Bonds().force1.Get(b);
    if (d.Bonds().second[b] == 0) f0 -= d.Bonds().force1.Get(b);
  }
  EXPECT_LT((f0 - e.force.Get(0)).norm(), 1e-15 * scale);
}

TEST(BondUpdate, RigidMotionOfAWholeSampleProducesNoLoad) {
  // Reference: forces and moments of a 1e-3 strain on the same sample.
  DiscreteDomain strained = Lattice(3);
  for (std::uint32_t i = 0; i < strained.ElementCount(); ++i)
    strained.Elements().position.x[i] *= 1.001;
  BondUpdate::Apply(strained, {});
  double strainForce = 0.;
  for (std::uint32_t b = 0; b < strained.BondCount(); ++b)
    strainForce = std::max(strainForce, strained.Bonds().force1.Get(b).norm());
  ASSERT_GT(strainForce, 0.);

  const Vector3d axes[] = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(),
                           Vector3d(1, -2, 0.5).normalized()};
  for (const Vector3d& axis : axes)
    for (double angle : {M_PI / 2., M_PI, 2. * M_PI, 2.5}) {
      DiscreteDomain d = Lattice(3);
      const Quaterniond rot(Eigen::AngleAxisd(angle, axis));
      for (std::uint32_t i = 0; i < d.ElementCount(); ++i) {
        d.Elements().position.Set(i, rot * d.Elements().position.Get(i) + Vector3d(1., -3., 7.));
        d.Elements().orientation.Set(i, rot * d.Elements().orientation.Get(i));
      }
      BondUpdate::Apply(d, {});
      for (std::uint32_t b = 0; b < d.BondCount(); ++b) {
        EXPECT_LT(d.Bonds().force1.Get(b).norm(), 1e-9 * strainForce);
        EXPECT_LT(d.Bonds().torque1.Get(b).norm(), 1e-9 * strainForce * 2. * R);
        EXPECT_LT(d.Bonds().torque2.Get(b).norm(), 1e-9 * strainForce * 2. * R);
      }
    }
}

TEST(BondUpdate, BeamBreaksWhenPrincipalStressReachesTheThreshold) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), R, Rho);
  d.AddSphere(Vector3d(2. * R, 0, 0), R, Rho);
  const double sigmaF = 1e8;
  d.MakeBeam(d.AddBond(0, 1), E, Nu, RadiusRatio, sigmaF);
  // Pure tension: sigma_I = E strain; breaks at strain sigma_f / E.
  const double strainAtFailure = sigmaF / E;
  d.Elements().position.x[1] = 2. * R * (1. + 0.99 * strainAtFailure);
  d.iteration = 41;
  BondUpdate::Apply(d, {});
  EXPECT_EQ(d.BrokenBondCount(), 0u);
  d.Elements().position.x[1] = 2. * R * (1. + 1.01 * strainAtFailure);
  d.iteration = 42;
  d.time = 4.2e-6;
  d.Elements().force.Fill(0.);
  BondUpdate::Apply(d, {});
  ASSERT_EQ(d.BrokenBondCount(), 1u);
  EXPECT_EQ(d.Bonds().brokenIteration[0], 42);
  EXPECT_DOUBLE_EQ(d.Bonds().brokenTime[0], 4.2e-6);
  EXPECT_NEAR(d.Bonds().brokenPosition.x[0], R * (1. + 1.01 * strainAtFailure), 1e-18);
  EXPECT_EQ(d.Elements().force.Get(1).norm(), 0.); // a broken bond no longer acts
}

} // namespace
