// Contact detection and the normal laws against closed forms (thesis §4.3.3, eqs 4.5-4.7).
#include "ContactImpact.hpp"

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
  EXPECT_EQ(bonded.ContactCount(), 0u); // progressive rupture: no force at the break
  bonded.Elements().position.x[1] -= 1e-7;
  update.Apply(bonded);
  ASSERT_EQ(bonded.ContactCount(), 1u); // crack closure: debonded pairs touch again
  EXPECT_NEAR(bonded.Contacts().normalForce[0], 1e6 * 1e-7, 1e-9);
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

namespace {

// Two identical spheres of radius r meet head-on at relative speed v under `update`, with a
// time step dt: the time in contact, the largest overlap and the restitution coefficient
// (separation speed over approach speed).
using ContactTest::Impact;

Impact HeadOn(ContactUpdate& update, double r, double v, double dt) {
  DiscreteDomain d;
  d.AddSphere(Vector3d(-r - 1e-9, 0, 0), r, 2500.);
  d.AddSphere(Vector3d(r + 1e-9, 0, 0), r, 2500.);
  d.Elements().velocity.Set(0, Vector3d(0.5 * v, 0, 0));
  d.Elements().velocity.Set(1, Vector3d(-0.5 * v, 0, 0));
  d.timeStep = dt;
  Impact out = ContactTest::RunImpact(update, d);
  out.restitution = (d.Elements().velocity.x[1] - d.Elements().velocity.x[0]) / v;
  return out;
}

constexpr double ImpactRadius = 1e-3, ImpactSpeed = 1., ImpactE = 70e9, ImpactNu = 0.2;

double ImpactMass() { return 2500. * 4. / 3. * M_PI * std::pow(ImpactRadius, 3); }

TEST(ContactImpact, ContinuousContactHalfPeriodAndRestitution) {
  // K = 4 E R1 R2 / (R1 + R2) = 2 E r; m* = m / 2. Undamped: in contact for half a period
  // pi sqrt(m* / K), elastic rebound. Damped at alpha: restitution exp(-pi a / sqrt(1 - a^2)).
  const double k = 2. * ImpactE * ImpactRadius, mStar = 0.5 * ImpactMass();
  const double halfPeriod = M_PI * std::sqrt(mStar / k);
  ContactUpdate elastic("Continuous", {ImpactE});
  const Impact free = HeadOn(elastic, ImpactRadius, ImpactSpeed, halfPeriod / 1000.);
  EXPECT_NEAR(free.contactTime, halfPeriod, 0.01 * halfPeriod);
  EXPECT_NEAR(free.restitution, 1., 1e-4);
  EXPECT_NEAR(free.maxOverlap, ImpactSpeed * std::sqrt(mStar / k), 1e-3 * free.maxOverlap);
  const double alpha = 0.1, expected = std::exp(-M_PI * alpha / std::sqrt(1. - alpha * alpha));
  ASSERT_NEAR(expected, 0.729, 5e-4);
  ContactUpdate damped("Continuous", {ImpactE}, {alpha});
  const Impact lossy = HeadOn(damped, ImpactRadius, ImpactSpeed, halfPeriod / 1000.);
  EXPECT_NEAR(lossy.restitution, expected, 0.01 * expected) << lossy.restitution;
  // Never attractive: the pair leaves when the force vanishes, before the overlap does, at
  // e = exp(-a / sqrt(1 - a^2) (pi - atan(2 a sqrt(1 - a^2) / (1 - 2 a^2)))) (Schwager and
  // Poeschel, Phys. Rev. E 2007), 0.7441 at a = 0.1.
  const double w = std::sqrt(1. - alpha * alpha);
  const double limited =
      std::exp(-alpha / w * (M_PI - std::atan(2. * alpha * w / (1. - 2. * alpha * alpha))));
  ContactUpdate repulsive("Continuous", {ImpactE}, {alpha, true});
  const Impact kept = HeadOn(repulsive, ImpactRadius, ImpactSpeed, halfPeriod / 1000.);
  EXPECT_NEAR(kept.restitution, limited, 0.01 * limited) << kept.restitution;
  EXPECT_GT(kept.restitution, lossy.restitution + 0.01);
}

TEST(ContactImpact, HertzMaximumOverlap) {
  // delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) (Johnson, Contact Mechanics, §11.4).
  const double mStar = 0.5 * ImpactMass(), rStar = 0.5 * ImpactRadius;
  const double eStar = ImpactE / (2. * (1. - ImpactNu * ImpactNu));
  const double deltaMax =
      std::pow(15. * mStar * ImpactSpeed * ImpactSpeed / (16. * eStar * std::sqrt(rStar)), 0.4);
  const double contactTime = 2.8683 * std::pow(mStar * mStar / (rStar * eStar * eStar), 0.2);
  ContactUpdate hertz("Hertz", {ImpactE, ImpactNu});
  const Impact impact = HeadOn(hertz, ImpactRadius, ImpactSpeed, contactTime / 2000.);
  EXPECT_NEAR(impact.maxOverlap, deltaMax, 0.005 * deltaMax);
  EXPECT_NEAR(impact.contactTime, contactTime, 0.005 * contactTime);
  EXPECT_NEAR(impact.restitution, 1., 1e-4);
}

// The damped Hertz impact as an independent ODE, m* x'' = -(C x^1.5 + c(x) x') with
// c(x) = 2 alpha sqrt(C sqrt(x) m*) and x(0) = 0, x'(0) = v, by classical Runge-Kutta with a
// step far below the contact time; returns the restitution -x'(end) / v.
double HertzRestitutionOde(double constant, double mStar, double alpha, double v, double h) {
  const auto accel = [&](double x, double u) {
    if (x <= 0.) return 0.;
    const double c = 2. * alpha * std::sqrt(constant * std::sqrt(x) * mStar);
    return -(constant * x * std::sqrt(x) + c * u) / mStar;
  };
  double x = 0., u = v;
  for (int s = 0; s < 100000000; ++s) {
    const double k1x = u, k1u = accel(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = accel(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = accel(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = accel(x + h * k3x, u + h * k3u);
    x += h / 6. * (k1x + 2. * k2x + 2. * k3x + k4x);
    u += h / 6. * (k1u + 2. * k2u + 2. * k3u + k4u);
    if (x < 0. && u < 0.) break; // separated
  }
  return -u / v;
}

TEST(ContactImpact, DampedHertzMatchesAnIndependentOdeIntegration) {
  const double mStar = 0.5 * ImpactMass(), rStar = 0.5 * ImpactRadius;
  const double eStar = ImpactE / (2. * (1. - ImpactNu * ImpactNu));
  const double constant = 4. / 3. * eStar * std::sqrt(rStar);
  const double contactTime = 2.8683 * std::pow(mStar * mStar / (rStar * eStar * eStar), 0.2);
  for (const double alpha : {0.05, 0.1, 0.3}) {
    ContactUpdate hertz("Hertz", {ImpactE, ImpactNu}, {alpha});
    const Impact impact = HeadOn(hertz, ImpactRadius, ImpactSpeed, contactTime / 4000.);
    const double reference =
        HertzRestitutionOde(constant, mStar, alpha, ImpactSpeed, contactTime / 1e5);
    EXPECT_LT(reference, 1. - alpha); // damped: well below an elastic rebound
    EXPECT_NEAR(impact.restitution, reference, 0.005 * reference) << "alpha " << alpha;
  }
}

} // namespace

#include "GranOO/DEM/BondUpdate.hpp"

namespace {

// Two spheres of radius r whose centres are `distance` apart (overlapping), tied by a beam.
DiscreteDomain OverlappingPair(double r, double distance, double failureStress) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), r, 2500.);
  d.AddSphere(Vector3d(distance, 0, 0), r, 2500.);
  d.MakeBeam(d.AddBond(0, 1), 7e10, 0.25, 0.5, failureStress);
  return d;
}

double NormalForce(const DiscreteDomain& d) {
  return d.ContactCount() ? d.Contacts().normalForce[0] : 0.;
}

TEST(ProgressiveRupture, ZeroForceAtTheBreakThenTheSpringThenTheContact) {
  const double r = 1e-3, E = 72.5e9, k = 2. * E * r; // eq 4.4 with R1 = R2 = r
  DiscreteDomain d = OverlappingPair(r, 1.90e-3, 0.);
  auto& x = d.Elements().position.x;
  ContactUpdate update("Continuous", {E});
  x[1] = 1.95e-3;
  d.Break(0); // while the spheres overlap by 0.05 mm
  EXPECT_EQ(d.Bonds().releaseLength[0], 1.95e-3);
  update.Apply(d);
  EXPECT_EQ(NormalForce(d), 0.); // the spring starts at zero force
  x[1] = 1.94e-3;
  update.Apply(d);
  EXPECT_NEAR(NormalForce(d), k * 0.01e-3, 1e-9 * k * 0.01e-3); // K (l0 - d), not K (2r - d)
  x[1] = 1.99e-3;
  update.Apply(d);
  EXPECT_EQ(NormalForce(d), 0.); // slack: one-sided
  EXPECT_GT(d.Bonds().releaseLength[0], 0.); // still overlapping: the spring lives on
  x[1] = 2.0e-3;
  update.Apply(d);
  EXPECT_EQ(d.Bonds().releaseLength[0], 0.); // separated: removed
  x[1] = 1.99e-3;
  update.Apply(d);
  EXPECT_NEAR(NormalForce(d), k * 0.01e-3, 1e-6 * k * 0.01e-3); // now the contact law, 2r - d
  // Without progressive rupture the broken pair is pushed apart at once by K (2r - d).
  DiscreteDomain sudden = OverlappingPair(r, 1.95e-3, 0.);
  sudden.Break(0);
  ContactUpdate immediate("Continuous", {E}, {0., false, false});
  immediate.Apply(sudden);
  EXPECT_NEAR(NormalForce(sudden), k * 0.05e-3, 1e-6 * k * 0.05e-3);
}

// The pair flies apart at 1 m/s until its beam breaks (sigma_f = 1e-4 E); returns the kinetic
// energy at the break and once the spheres no longer overlap.
std::pair<double, double> KineticEnergyAcrossTheBreak(bool progressive) {
  const double r = 1e-3;
  DiscreteDomain d = OverlappingPair(r, 1.9e-3, 7e6);
  d.Elements().velocity.Set(0, Vector3d(-0.5, 0, 0));
  d.Elements().velocity.Set(1, Vector3d(0.5, 0, 0));
  const double axial = 7e10 * M_PI * 0.25 * r * r / 1.9e-3;
  d.timeStep = 0.01 * std::sqrt(d.Elements().mass[0] / axial);
  ContactUpdate update("Continuous", {72.5e9}, {0., false, progressive});
  const auto kinetic = [&] {
    double sum = 0.;
    for (std::uint32_t i = 0; i < 2; ++i)
      sum += 0.5 * d.Elements().mass[i] * d.Elements().velocity.Get(i).squaredNorm();
    return sum;
  };
  double atBreak = -1.;
  for (int s = 0; s < 1000000; ++s) {
    d.Elements().force.Fill(0.);
    d.Elements().torque.Fill(0.);
    DEM::BondUpdate::Apply(d, {});
    const bool broken = d.BrokenBondCount() > 0;
    update.Apply(d);
    DEM::VelocityVerlet::IntegrateLinear(d);
    DEM::VelocityVerlet::IntegrateAngular(d);
    if (broken && atBreak < 0.) atBreak = kinetic();
    if (d.Elements().position.x[1] - d.Elements().position.x[0] > 2. * r + 1e-6) break;
  }
  return {atBreak, kinetic()};
}

TEST(ProgressiveRupture, TheBreakCreatesNoEnergy) {
  const auto [atBreak, after] = KineticEnergyAcrossTheBreak(true);
  ASSERT_GT(atBreak, 0.);
  EXPECT_NEAR(after, atBreak, 1e-12 * atBreak); // nothing pushes the pair once it broke
  // A contact at once would push with K (2r - d) and add about K (2r - d)^2 / 2.
  const auto [suddenAtBreak, suddenAfter] = KineticEnergyAcrossTheBreak(false);
  EXPECT_GT(suddenAfter, suddenAtBreak * (1. + 1e-3));
}

} // namespace

namespace {

// The overlapping pairs of a domain by brute force over all pairs.
std::set<std::pair<std::uint32_t, std::uint32_t>> BruteForce(const DiscreteDomain& d) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  const auto& e = d.Elements();
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    for (std::uint32_t j = i + 1; j < d.ElementCount(); ++j)
      if ((e.position.Get(i) - e.position.Get(j)).norm() < e.radius[i] + e.radius[j])
        pairs.emplace(i, j);
  return pairs;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> Found(const DiscreteDomain& d) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t k = 0; k < d.ContactCount(); ++k)
    pairs.emplace(d.Contacts().first[k], d.Contacts().second[k]);
  return pairs;
}

// 2000 spheres of radius 0.01-0.03 in a unit box, 5 % of them three times larger.
DiscreteDomain PolydisperseCloud(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0., 1.), radius(0.01, 0.03);
  DiscreteDomain d;
  for (int i = 0; i < 2000; ++i)
    d.AddSphere(Vector3d(u(rng), u(rng), u(rng)), (i % 20 == 0 ? 3. : 1.) * radius(rng), 1000.);
  return d;
}

TEST(ContactDetection, LargeSpheresAmongSmallOnesAreFoundLikeByBruteForce) {
  DiscreteDomain d = PolydisperseCloud(5);
  ContactUpdate update("LinearSpring", {1.});
  update.Apply(d);
  const auto expected = BruteForce(d);
  EXPECT_GT(expected.size(), 200u);
  EXPECT_EQ(Found(d), expected);
}

TEST(ContactDetection, AFragmentFlungFarAwayKeepsTheSearchLinear) {
  DiscreteDomain d = PolydisperseCloud(6);
  d.Elements().position.Set(7, Vector3d(1e6, -3e5, 2e6)); // a fragment a thousand km away
  ContactUpdate update("LinearSpring", {1.});
  update.Apply(d);
  EXPECT_EQ(Found(d), BruteForce(d));
  // A dense grid over the bounding box would need ~1e20 cells, a coarsened one puts the whole
  // cloud in one cell: the Verlet list holds only near pairs (about twice the contacts here).
  EXPECT_LT(update.CandidateCount(), 4 * BruteForce(d).size() + 100);
}

TEST(ContactDetection, TheVerletListFollowsAMovingCloudWithFewRebuilds) {
  DiscreteDomain d = PolydisperseCloud(7);
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0., 1.);
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    d.Elements().velocity.Set(i, 0.02 * Vector3d(g(rng), g(rng), g(rng)));
  ContactUpdate update("LinearSpring", {1.});
  const int steps = 60;
  for (int s = 0; s < steps; ++s) { // free flight, 1e-3 of the mean radius per step
    for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
      d.Elements().position.Add(i, 1e-3 * d.Elements().velocity.Get(i));
    update.Apply(d);
    ASSERT_EQ(Found(d), BruteForce(d)) << "step " << s;
  }
  EXPECT_LT(update.Rebuilds(), static_cast<std::size_t>(steps) / 4);
}

} // namespace
