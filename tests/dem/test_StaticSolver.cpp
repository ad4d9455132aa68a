// DEM::StaticSolver and DEM::StaticFailure against independent references:
//  * the finite-difference beam tangent at rest against the closed-form 12x12 Euler-Bernoulli
//    stiffness matrix;
//  * a one-beam cantilever and a 10-beam chain against beam theory: tension F L/(E S), tip
//    deflection F L^3/(3 E I) and rotation F L^2/(2 E I), torsion T L/(G Io) (the cubic beam
//    element is exact at the nodes for end loads, so the chain must match too);
//  * a disordered bonded lattice: the support reaction equals the load, and the strain energy
//    equals half the work of the load (Clapeyron), both being consequences of equilibrium and
//    linearity that the solver does not impose;
//  * the displacement-controlled rupture of one beam: the peak force equals sigma_f S, at the
//    imposed elongation sigma_f L / E;
//  * two parallel beams of thresholds sigma_f and 3 sigma_f: the first break halves the force
//    (2 sigma_f S -> sigma_f S), so a Drop of 0.4 ends the test there and a Drop of 0.6 goes on
//    to the second break, at the new peak 3 sigma_f S.
#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/StaticFailure.hpp"
#include "GranOO/DEM/StaticSolver.hpp"
#include "GranOO/Util/Error.hpp"

#include "CubicSample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using DEM::DiscreteDomain;
using DEM::StaticSolver;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double E = 2e9, Nu = 0.25, Radius = 1e-3, Ratio = 0.6;
const double BeamR = Ratio * Radius;
const double S = M_PI * BeamR * BeamR, I = M_PI * std::pow(BeamR, 4) / 4., Io = 2. * I;
const double G = E / (2. * (1. + Nu));

// n + 1 spheres along X, 2 r apart, tied by n beams; element 0 clamped.
DiscreteDomain Chain(int n, double failureStress = 0.) {
  DiscreteDomain d;
  for (int i = 0; i <= n; ++i) d.AddSphere(Vector3d(2. * Radius * i, 0., 0.), Radius, 1000.);
  for (int i = 0; i < n; ++i) d.MakeBeam(d.AddBond(i, i + 1), E, Nu, Ratio, failureStress);
  return d;
}

void Clamp(StaticSolver& s, const DiscreteDomain& d, std::uint32_t i) {
  s.Prescribe(i, d.Elements().initialPosition.Get(i), d.Elements().initialOrientation.Get(i));
}

TEST(StaticSolver, BeamTangentAtRestIsTheEulerBernoulliStiffnessMatrix) {
  DiscreteDomain d = Chain(1);
  const double L = 2. * Radius;
  const StaticSolver::Matrix12 k = StaticSolver::BondTangent(
      d.Bonds(), 0, Vector3d::Zero(), Quaterniond::Identity(), Vector3d(L, 0., 0.),
      Quaterniond::Identity(), 1e-9, 1e-6);
  // Closed form, DOFs (u1, theta1, u2, theta2), x along the beam.
  StaticSolver::Matrix12 ref = StaticSolver::Matrix12::Zero();
  auto sym = [&](int i, int j, double v) { ref(i, j) = ref(j, i) = v; };
  const double a = E * S / L, t = G * Io / L;
  const double k12 = 12. * E * I / std::pow(L, 3), k6 = 6. * E * I / (L * L);
  const double k4 = 4. * E * I / L, k2 = 2. * E * I / L;
  sym(0, 0, a), sym(6, 6, a), sym(0, 6, -a);
  sym(3, 3, t), sym(9, 9, t), sym(3, 9, -t);
  // bending in (x, y): v = 1, 7; theta_z = 5, 11
  sym(1, 1, k12), sym(7, 7, k12), sym(1, 7, -k12);
  sym(1, 5, k6), sym(1, 11, k6), sym(5, 7, -k6), sym(7, 11, -k6);
  sym(5, 5, k4), sym(11, 11, k4), sym(5, 11, k2);
  // bending in (x, z): w = 2, 8; theta_y = 4, 10 (opposite couplings)
  sym(2, 2, k12), sym(8, 8, k12), sym(2, 8, -k12);
  sym(2, 4, -k6), sym(2, 10, -k6), sym(4, 8, k6), sym(8, 10, k6);
  sym(4, 4, k4), sym(10, 10, k4), sym(4, 10, k2);
  const double scale = ref.cwiseAbs().maxCoeff();
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      // Rotational entries compared at the scale of a rotation DOF times the length L.
      const double w = ((i % 6) >= 3 ? 1. / L : 1.) * ((j % 6) >= 3 ? 1. / L : 1.);
      EXPECT_NEAR(k(i, j) * w, ref(i, j) * w, 1e-6 * scale) << "entry " << i << "," << j;
    }
}

struct TipCase {
  const char* name;
  Vector3d force, torque;
};

// Tip response of a clamped chain of n beams (length L = 2 r n) against beam theory.
void CheckCantilever(int n) {
  const double L = 2. * Radius * n;
  // Strains and rotations ~1e-5: the geometric non-linearity is below 1e-9.
  const double F = 1e-5 * E * S;
  const double Fb = 1e-5 * 3. * E * I / (L * L); // tip deflection 1e-5 L
  const double T = 1e-5 * G * Io / L;
  const TipCase cases[] = {{"tension", {F, 0., 0.}, Vector3d::Zero()},
                           {"bending y", {0., Fb, 0.}, Vector3d::Zero()},
                           {"bending z", {0., 0., Fb}, Vector3d::Zero()},
                           {"torsion", Vector3d::Zero(), {T, 0., 0.}}};
  for (const TipCase& c : cases) {
    SCOPED_TRACE(std::string(c.name) + ", " + std::to_string(n) + " beam(s)");
    DiscreteDomain d = Chain(n);
    StaticSolver s(d);
    Clamp(s, d, 0);
    s.SetForce(n, c.force);
    s.SetTorque(n, c.torque);
    const StaticSolver::Result r = s.Solve({});
    ASSERT_TRUE(r.converged) << r.residual;
    const Vector3d u = d.Elements().position.Get(n) - d.Elements().initialPosition.Get(n);
    const Quaterniond q = d.Elements().orientation.Get(n);
    const Eigen::AngleAxisd turn(q);
    const Vector3d theta = turn.angle() * turn.axis();
    const double bendDeflection = Fb * std::pow(L, 3) / (3. * E * I);
    const double bendRotation = Fb * L * L / (2. * E * I);
    if (c.force.x() != 0.) {
      EXPECT_NEAR(u.x(), F * L / (E * S), 1e-6 * F * L / (E * S));
    } else if (c.force.y() != 0.) {
      EXPECT_NEAR(u.y(), bendDeflection, 1e-5 * bendDeflection);
      EXPECT_NEAR(theta.z(), bendRotation, 1e-5 * bendRotation); // y' = +theta_z
    } else if (c.force.z() != 0.) {
      EXPECT_NEAR(u.z(), bendDeflection, 1e-5 * bendDeflection);
      EXPECT_NEAR(theta.y(), -bendRotation, 1e-5 * bendRotation); // z' = -theta_y
    } else {
      const double phi = T * L / (G * Io);
      EXPECT_NEAR(theta.x(), phi, 1e-6 * phi);
      EXPECT_NEAR(u.norm(), 0., 1e-9 * phi * L);
    }
    // Reaction = load: the clamp carries minus the applied force.
    const Vector3d reaction = -s.BondForceOn({0});
    EXPECT_NEAR((reaction + c.force).norm(), 0., 1e-8 * F);
  }
}

TEST(StaticSolver, OneBeamCantileverMatchesBeamTheory) { CheckCantilever(1); }
TEST(StaticSolver, TenBeamChainMatchesBeamTheory) { CheckCantilever(10); }

// Per-axis prescription: the tip of a 4-beam chain pulled along X by u (X imposed) while a
// lateral force acts on it (Y, Z free): the axial reaction is E S u / L and the tip is a
// cantilever end, F L^3 / (3 E I), held besides by the solver's sliding spring on free
// components, SlideStiffnessRatio E S / l (l = 2 r, one beam): deflection
// F / (3 E I / L^3 + k_slide). The
// strain u / L = 1e-8 and the deflection 1e-7 L keep the geometric couplings below 1e-6: the
// tension's stiffening of the bending, 1 - (2/5) N L^2 / (E I) (at a strain of 1e-5 the solver
// gives the -0.28% of that formula), and the chord's lengthening by the deflection, (dy / L)^2.
TEST(StaticSolver, ImposedAxialDisplacementWithFreeLateralComponents) {
  const int n = 4;
  const double L = 2. * Radius * n, u = 1e-8 * L, Fb = 1e-7 * 3. * E * I / (L * L);
  DiscreteDomain d = Chain(n);
  StaticSolver s(d);
  Clamp(s, d, 0);
  s.Prescribe(n, d.Elements().initialPosition.Get(n) + Vector3d(u, 0., 0.), 1);
  s.SetForce(n, Vector3d(0., Fb, 0.));
  const StaticSolver::Result r = s.Solve({});
  ASSERT_TRUE(r.converged) << r.residual;
  const Vector3d tip = d.Elements().position.Get(n) - d.Elements().initialPosition.Get(n);
  const double bending = 3. * E * I / std::pow(L, 3), slide = StaticSolver::SlideStiffnessRatio * E * S / (2. * Radius);
  const double deflection = Fb / (bending + slide);
  EXPECT_GT(slide / bending, 50. * 1e-5); // the spring's share (~0.1) is well above the tolerance
  EXPECT_NEAR(tip.x(), u, 1e-15);
  EXPECT_NEAR(tip.y(), deflection, 1e-5 * deflection);
  EXPECT_NEAR(tip.z(), 0., 1e-9 * deflection);
  const Vector3d pull = -s.BondForceOn({static_cast<std::uint32_t>(n)});
  EXPECT_NEAR(pull.x(), E * S * u / L, 1e-5 * E * S * u / L); // the plate's reaction
  EXPECT_NEAR(pull.y(), bending * deflection, 1e-5 * Fb);      // the beams' share of Fb
  EXPECT_THROW(s.Prescribe(n, Vector3d::Zero(), 0), Util::Error);
}

TEST(StaticSolver, BondedLatticeReactionEqualsLoadAndEnergyIsHalfTheWork) {
  DiscreteDomain d = DisorderedCubicSample(6, 7);
  for (std::uint32_t b = 0; b < d.BondCount(); ++b) d.MakeBeam(b, E, Nu, Ratio, 0.);
  const int n = 6;
  std::vector<std::uint32_t> minFace, maxFace;
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) {
    const int layer = static_cast<int>(i) / (n * n);
    if (layer == 0) minFace.push_back(i);
    if (layer == n - 1) maxFace.push_back(i);
  }
  StaticSolver s(d);
  for (std::uint32_t i : minFace) Clamp(s, d, i);
  const Vector3d total(1e-5 * E * S, 3e-6 * E * S, -2e-6 * E * S);
  for (std::uint32_t i : maxFace) s.SetForce(i, total / double(maxFace.size()));
  const StaticSolver::Result r = s.Solve({});
  ASSERT_TRUE(r.converged) << r.residual;
  EXPECT_LE(r.iterations, 6);
  EXPECT_NEAR((s.BondForceOn(minFace) - total).norm(), 0., 1e-7 * total.norm());
  // Work of the load (equal forces: total . mean displacement of the face) and strain energy.
  Vector3d meanDisplacement = Vector3d::Zero();
  for (std::uint32_t i : maxFace)
    meanDisplacement += d.Elements().position.Get(i) - d.Elements().initialPosition.Get(i);
  meanDisplacement /= double(maxFace.size());
  const double work = total.dot(meanDisplacement);
  d.Elements().force.Fill(0.);
  d.Elements().torque.Fill(0.);
  DEM::BondUpdate::Apply(d, {true, false});
  EXPECT_NEAR(d.energy.Strain(), 0.5 * work, 1e-4 * work); // Clapeyron, thesis Appendix D
}

TEST(StaticSolver, AnUnsupportedLoadedClusterStaysInPlaceAndIsCounted) {
  DiscreteDomain d = Chain(3);
  d.Break(1); // elements 2-3 lose their support
  StaticSolver s(d);
  Clamp(s, d, 0);
  s.SetForce(1, Vector3d(1e-3, 0., 0.));
  s.SetForce(3, Vector3d(1., 0., 0.));
  const StaticSolver::Result r = s.Solve({});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.unsupportedLoaded, 1u);
  EXPECT_EQ(d.Elements().position.Get(3), d.Elements().initialPosition.Get(3));
  EXPECT_GT(d.Elements().position.Get(1).x(), d.Elements().initialPosition.Get(1).x());
}

TEST(StaticFailure, OneBeamBreaksAtSigmaFTimesItsSection) {
  const double sigmaF = 1e7;
  DiscreteDomain d = Chain(1, sigmaF);
  const double L = 2. * Radius;
  StaticSolver s(d);
  Clamp(s, d, 0);
  const double unit = 0.1 * sigmaF * L / E; // the breaking elongation is 10 units
  auto prescribe = [&](double factor) {
    s.Prescribe(1, Vector3d(L + factor * unit, 0., 0.), Quaterniond::Identity());
  };
  auto measure = [&]() { return -s.BondForceOn({1}).x(); };
  DEM::StaticFailure::Options options;
  options.maxIncrement = 3.;
  const DEM::StaticFailure::Result r = DEM::StaticFailure::Run(s, d, prescribe, measure, options);
  ASSERT_TRUE(r.failed);
  const double peak = r.curve[r.peak].measure;
  EXPECT_NEAR(peak, sigmaF * S, 2. * options.overshoot * sigmaF * S); // eq 3.21-3.23: N/S
  EXPECT_NEAR(r.curve[r.peak].factor, 10., 2. * options.overshoot * 10.);
  EXPECT_EQ(r.curve.back().broken, 1u);
  EXPECT_NEAR(r.curve.back().measure, 0., 1e-12 * peak);
}

// Two beams between the same elements, the same stiffness, thresholds 3 sigmaF (bond 0) and
// sigmaF (bond 1).
DEM::StaticFailure::Result PullParallelBeams(double drop, double sigmaF) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), Radius, 1000.);
  d.AddSphere(Vector3d(2. * Radius, 0., 0.), Radius, 1000.);
  d.MakeBeam(d.AddBond(0, 1), E, Nu, Ratio, 3. * sigmaF);
  d.MakeBeam(d.AddBond(0, 1), E, Nu, Ratio, sigmaF);
  StaticSolver s(d);
  Clamp(s, d, 0);
  const double L = 2. * Radius, unit = 0.1 * sigmaF * L / E;
  auto prescribe = [&](double factor) {
    s.Prescribe(1, Vector3d(L + factor * unit, 0., 0.), Quaterniond::Identity());
  };
  auto measure = [&]() { return -s.BondForceOn({1}).x(); };
  DEM::StaticFailure::Options options;
  options.maxIncrement = 3.;
  options.drop = drop;
  return DEM::StaticFailure::Run(s, d, prescribe, measure, options);
}

TEST(StaticFailure, DropEndsTheTestAtTheFirstLoadFallThatLarge) {
  const double sigmaF = 1e7, tolerance = 2. * DEM::StaticFailure::Options{}.overshoot;
  const DEM::StaticFailure::Result early = PullParallelBeams(0.4, sigmaF);
  ASSERT_TRUE(early.failed);
  EXPECT_FALSE(early.unstable);
  EXPECT_EQ(early.curve.back().broken, 1u);
  EXPECT_NEAR(early.curve[early.peak].measure, 2. * sigmaF * S, tolerance * 2. * sigmaF * S);
  EXPECT_NEAR(early.curve.back().measure, 0.5 * early.curve[early.peak].measure,
              1e-9 * sigmaF * S);

  const DEM::StaticFailure::Result late = PullParallelBeams(0.6, sigmaF);
  ASSERT_TRUE(late.failed);
  EXPECT_EQ(late.curve.back().broken, 2u);
  EXPECT_NEAR(late.curve[late.peak].measure, 3. * sigmaF * S, tolerance * 3. * sigmaF * S);
  EXPECT_NEAR(late.curve[late.peak].factor, 30., tolerance * 30.);
  // The weak beam first, although its index is the larger.
  EXPECT_EQ(early.order, std::vector<std::uint32_t>({1}));
  EXPECT_EQ(late.order, std::vector<std::uint32_t>({1, 0}));
}

} // namespace
