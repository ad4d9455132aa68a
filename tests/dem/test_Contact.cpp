// Contact detection and the normal laws against closed forms (thesis §4.3.3, eqs 4.5-4.7).
#include "GranOO/DEM/ContactLaw.hpp"
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace {

using DEM::ContactUpdate;
using DEM::DiscreteDomain;
using Eigen::Vector3d;

TEST(ContactLaw, HertzEffectiveModulusIsTheStandardOne) {
  // Glass on steel, by hand: 1/E* = 0.9516/70e9 + 0.91/210e9 = 1.7927e-11 /Pa -> E* = 55.78 GPa.
  const double expected = 1. / ((1. - 0.22 * 0.22) / 70e9 + (1. - 0.3 * 0.3) / 210e9);
  EXPECT_NEAR(DEM::ContactLaw::EffectiveModulus(70e9, 0.22, 210e9, 0.3), expected, 1e-6 * expected);
  EXPECT_NEAR(expected, 55.78e9, 0.01e9);
  EXPECT_DOUBLE_EQ(DEM::ContactLaw::EffectiveRadius(2., 2.), 1.);
}

DiscreteDomain TwoSpheres(double r1, double r2, double overlap) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), r1, 2500.);
  d.AddSphere(Vector3d(r1 + r2 - overlap, 0, 0), r2, 2500.);
  return d;
}

TEST(ContactUpdate, HertzForceOfTwoSpheres) {
  const double r1 = 1e-3, r2 = 2e-3, delta = 1e-6, E = 70e9, nu = 0.2;
  DiscreteDomain d = TwoSpheres(r1, r2, delta);
  ContactUpdate update("Hertz", {E, nu});
  update.Apply(d);
  ASSERT_EQ(d.ContactCount(), 1u);
  // F = 4/3 E* sqrt(R*) delta^1.5 with E* = E / (2 (1 - nu^2)), R* = r1 r2 / (r1 + r2).
  const double eStar = E / (2. * (1. - nu * nu)), rStar = r1 * r2 / (r1 + r2);
  const double expected = 4. / 3. * eStar * std::sqrt(rStar) * std::pow(delta, 1.5);
  EXPECT_NEAR(d.Contacts().normalForce[0], expected, 1e-9 * expected);
  EXPECT_NEAR(d.Elements().force.x[0], -expected, 1e-9 * expected); // pushed apart
  EXPECT_NEAR(d.Elements().force.x[1], expected, 1e-9 * expected);
  EXPECT_NEAR(d.Contacts().overlap[0], delta, 1e-15);
}

TEST(ContactUpdate, LinearSpringTouchingSeparatedAndBonded) {
  ContactUpdate update("LinearSpring", {1e6});
  DiscreteDomain pressed = TwoSpheres(1e-3, 1e-3, 1e-6);
  update.Apply(pressed);
  ASSERT_EQ(pressed.ContactCount(), 1u);
  EXPECT_NEAR(pressed.Contacts().normalForce[0], 1e6 * 1e-6, 1e-12);
  DiscreteDomain apart = TwoSpheres(1e-3, 1e-3, -1e-9);
  update.Apply(apart);
  EXPECT_EQ(apart.ContactCount(), 0u); // unilateral: no force at a distance
  DiscreteDomain tangent = TwoSpheres(1e-3, 1e-3, 0.);
  update.Apply(tangent);
  EXPECT_EQ(tangent.Elements().force.Get(0).norm(), 0.); // exact touching carries no load
  DiscreteDomain bonded = TwoSpheres(1e-3, 1e-3, 1e-6);
  bonded.AddBond(0, 1);
  update.Apply(bonded);
  EXPECT_EQ(bonded.ContactCount(), 0u); // an intact bond replaces the contact
  bonded.Break(0);
  update.Apply(bonded);
  EXPECT_EQ(bonded.ContactCount(), 1u); // crack closure: debonded pairs touch again
}

TEST(ContactUpdate, GridFindsExactlyTheOverlappingPairsOfARandomCloud) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0., 1.), radius(0.01, 0.03);
  DiscreteDomain d;
  for (int i = 0; i < 2000; ++i) d.AddSphere(Vector3d(u(rng), u(rng), u(rng)), radius(rng), 1000.);
  ContactUpdate update("LinearSpring", {1.});
  update.Apply(d);
  std::set<std::pair<std::uint32_t, std::uint32_t>> found, expected;
  for (std::size_t k = 0; k < d.ContactCount(); ++k)
    found.emplace(d.Contacts().first[k], d.Contacts().second[k]);
  const auto& e = d.Elements();
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) // brute force reference, O(N^2)
    for (std::uint32_t j = i + 1; j < d.ElementCount(); ++j)
      if ((e.position.Get(i) - e.position.Get(j)).norm() < e.radius[i] + e.radius[j])
        expected.emplace(i, j);
  EXPECT_GT(expected.size(), 100u);
  EXPECT_EQ(found, expected);
}

TEST(ContactUpdate, ContactStiffnessEntersTheTimeStep) {
  DiscreteDomain d = TwoSpheres(1e-3, 1e-3, 1e-6);
  ContactUpdate update("LinearSpring", {1e6});
  update.Apply(d);
  EXPECT_NEAR(DEM::CriticalTimeStep::Compute(d), std::sqrt(d.Elements().mass[0] / 1e6), 1e-15);
}

} // namespace

namespace {

TEST(ContactUpdate, HertzImpactReboundsElasticallyWithTheHertzContactTime) {
  // Two identical spheres meet head-on at relative speed v. Hertz theory: elastic rebound
  // (same speed back) after a contact time t = 2.8683 (m*^2 / (R* E*^2 v))^(1/5), written
  // with m* = m/2, R* = R/2, E* = E / (2 (1 - nu^2)) (Johnson, Contact Mechanics, §11.4).
  const double r = 1e-3, rho = 2500., E = 70e9, nu = 0.2, v = 1.;
  DiscreteDomain d;
  d.AddSphere(Vector3d(-r - 1e-6, 0, 0), r, rho);
  d.AddSphere(Vector3d(r + 1e-6, 0, 0), r, rho);
  d.Elements().velocity.Set(0, Vector3d(0.5 * v, 0, 0));
  d.Elements().velocity.Set(1, Vector3d(-0.5 * v, 0, 0));
  const double m = d.Elements().mass[0];
  const double mStar = m / 2., rStar = r / 2., eStar = E / (2. * (1. - nu * nu));
  const double contactTime = 2.8683 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
  d.timeStep = contactTime / 2000.;
  ContactUpdate update("Hertz", {E, nu});
  int inContact = 0;
  bool touched = false;
  for (int s = 0; s < 100000; ++s) { // until the pair has touched and separated again
    d.Elements().force.Fill(0.);
    update.Apply(d);
    const bool touching = d.ContactCount() > 0;
    inContact += touching ? 1 : 0;
    if (touched && !touching) break;
    touched = touched || touching;
    DEM::VelocityVerlet::IntegrateLinear(d);
  }
  // Elastic law, symplectic integrator: the speed comes back to 1e-4 (dt = t_c / 2000).
  EXPECT_NEAR(d.Elements().velocity.x[0], -0.5 * v, 1e-4 * v);
  EXPECT_NEAR(d.Elements().velocity.x[1], 0.5 * v, 1e-4 * v);
  // Contact time to the step resolution plus the 4-digit constant: 0.2%.
  EXPECT_NEAR(inContact * d.timeStep, contactTime, 2e-3 * contactTime);
}

} // namespace

#include "GranOO/DEM/Contact.hpp"

namespace {

TEST(ContactUpdate, ContactHandleViewsTheLastDetection) {
  DiscreteDomain d = TwoSpheres(1e-3, 1e-3, 2e-6);
  ContactUpdate update("LinearSpring", {1e6});
  update.Apply(d);
  const DEM::Contact c(d, 0);
  EXPECT_EQ(c.GetLawName(), "LinearSpring");
  EXPECT_EQ(c.GetFirst(), 0u);
  EXPECT_EQ(c.GetSecond(), 1u);
  EXPECT_NEAR(c.GetOverlap(), 2e-6, 1e-15);
  EXPECT_NEAR(c.GetNormalForce(), 2., 1e-9);                    // k delta = 1e6 * 2e-6
  EXPECT_NEAR(c.GetForceOnFirst().X(), -2., 1e-9);               // pushed away from the second
  EXPECT_EQ((c.GetForceOnFirst().GetEigen() - d.Elements().force.Get(0)).norm(), 0.);
}

} // namespace
