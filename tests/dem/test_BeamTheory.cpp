// Regression of the DEM beam bond against beam theory (issue item 9a-9c), driven through the core
// API with a step loop written here (no XML runner, no plugin):
//   a. one beam, element 0 clamped: static tip response to the four cantilever load cases;
//   b. the 1D chains of thesis §3.5 (eqs 3.15-3.19, Appendix E): first-mode periods in
//      tension, bending and torsion against the discrete chain's exact eigenfrequency and the
//      continuum;
//   c. the helical spring of thesis Appendix C.6 (Table C.1, eqs C.33-C.35).
//
// Step loop (Algorithm 1 of thesis §2.1.3 in a practical order, GAP-16: docs/decisions.md,
// Time integration): reset loads, apply the external load, bond reactions (DEM::BondUpdate::Apply),
// Cundall local damping for the quasi-static cases, velocity Verlet (DEM::VelocityVerlet), then the
// kinematic boundary conditions.
#include "GranOO/DEM/BeamBond.hpp"
#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <complex>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace {

using DEM::DiscreteDomain;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double NoFailure = 1e300;

// ------------------------------------------------------------------------------------------
// Step-loop helpers

void ResetLoads(DiscreteDomain& d) {
  d.Elements().force.Fill(0.);
  d.Elements().torque.Fill(0.);
}

// Cundall local damping, per component: f <- f - alpha |f| sign(v), same on torques with the
// angular velocity (what the standard plugin ApplyLocalDamping does). The velocity in the arrays
// is v_{n-1}.
void CundallDamping(DiscreteDomain& d, double alpha) {
  DEM::ElementArrays& e = d.Elements();
  DEM::Vec3Array* const loads[2] = {&e.force, &e.torque};
  const DEM::Vec3Array* const rates[2] = {&e.velocity, &e.angularVelocity};
  auto damp = [alpha](std::vector<double>& f, const std::vector<double>& v) {
    for (std::size_t i = 0; i < f.size(); ++i)
      f[i] -= alpha * std::abs(f[i]) * static_cast<double>((v[i] > 0.) - (v[i] < 0.));
  };
  for (int k = 0; k < 2; ++k) {
    damp(loads[k]->x, rates[k]->x);
    damp(loads[k]->y, rates[k]->y);
    damp(loads[k]->z, rates[k]->z);
  }
}

void Integrate(DiscreteDomain& d) {
  DEM::VelocityVerlet::IntegrateLinear(d);
  DEM::VelocityVerlet::IntegrateAngular(d);
  d.time += d.timeStep;
  ++d.iteration;
}

// Clamp: element i back to its reference placement, at rest (its stored accelerations too, so
// that nothing of the reaction it received leaks into the next velocity update).
void Clamp(DiscreteDomain& d, std::uint32_t i) {
  DEM::ElementArrays& e = d.Elements();
  e.position.Set(i, e.initialPosition.Get(i));
  e.orientation.Set(i, e.initialOrientation.Get(i));
  for (DEM::Vec3Array* a :
       {&e.velocity, &e.angularVelocity, &e.acceleration, &e.angularAcceleration})
    a->Set(i, Vector3d::Zero());
}

void ReactionsOnly(DiscreteDomain& d) { DEM::BondUpdate::Apply(d, {false, false}); }

// Rotation vector of element i relative to its reference orientation.
Vector3d RotationOf(const DiscreteDomain& d, std::uint32_t i) {
  const Quaterniond q =
      d.Elements().orientation.Get(i) * d.Elements().initialOrientation.Get(i).conjugate();
  const Eigen::AngleAxisd aa(q);
  const double angle = aa.angle() > M_PI ? aa.angle() - 2. * M_PI : aa.angle();
  return angle * aa.axis();
}

Vector3d DisplacementOf(const DiscreteDomain& d, std::uint32_t i) {
  return d.Elements().position.Get(i) - d.Elements().initialPosition.Get(i);
}

// Time step of the dynamic cases: half the stability limit of velocity Verlet, 2/omega_max,
// estimated by power iteration on the free system (clamps only lower omega_max). The estimate is
// tight to a few percent (docs/decisions.md: 0.9x the limit is stable, 1.1x blows up), so 0.5x
// has a wide margin; it is 0.87 t_os (chains) to 1.0 t_os (helices) of eq 4.13 (reported).
double DynamicTimeStep(const DiscreteDomain& d) {
  return 0.5 * DEM::CriticalTimeStep::EstimateStabilityLimit(d).criticalStep;
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Section properties of thesis §3.2 for a beam of radius r.
struct Section {
  double S, I, Io;
  explicit Section(double r)
      : S(M_PI * r * r), I(M_PI * std::pow(r, 4) / 4.), Io(M_PI * std::pow(r, 4) / 2.) {}
};

double ShearModulus(double E, double nu) { return E / (2. * (1. + nu)); } // thesis eq 3.13

// ------------------------------------------------------------------------------------------
// a. One beam, element 0 clamped, quasi-static tip loads.
//
// Two elements of different radii r1, r2 at a distance L (the rest length); the beam radius is
// r_mu = RadiusRatio (r1 + r2)/2 (thesis eq 3.5). A two-node Euler-Bernoulli beam under tip
// loads is exact (cubic Hermite statics), so the static tip state equals the cantilever closed
// forms; loads are sized for 1e-5 strains or rotations, where the geometric non-linearity of the
// law (exact rotations, current length) is O(1e-5) relative.

namespace cantilever {
constexpr double E = 1e9, Nu = 0.3, R1 = 0.004, R2 = 0.006, L = 0.012, Ratio = 0.5, Density = 1000.;
const double BeamRadius = Ratio * 0.5 * (R1 + R2); // 2.5 mm
const Section Sec(BeamRadius);
const double EI = E * Sec.I, ES = E * Sec.S, GIo = ShearModulus(E, Nu) * Sec.Io;
} // namespace cantilever

struct TipLoad {
  const char* name;
  Vector3d force, torque;
  double tolerance;
};

struct StaticResult {
  Vector3d displacement, rotation;
  long steps = 0;
  bool converged = false;
};

StaticResult SolveCantilever(const TipLoad& load) {
  using namespace cantilever;
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), R1, Density);
  d.AddSphere(Vector3d(L, 0., 0.), R2, Density);
  d.MakeBeam(d.AddBond(0, 1), E, Nu, Ratio, NoFailure);
  EXPECT_NEAR(DEM::BeamBond(d, 0).GetRadius(), BeamRadius, 1e-15);
  // dt = 0.3 t_os (eq 4.13); the true stability limit is larger (docs/decisions.md).
  d.timeStep = 0.3 * DEM::CriticalTimeStep::Compute(d);
  const double loadScale = load.force.norm() + load.torque.norm() / L;
  StaticResult r;
  const long maxSteps = 2000000;
  for (long s = 0; s < maxSteps; ++s) {
    ResetLoads(d);
    d.Elements().force.Add(1, load.force);
    d.Elements().torque.Add(1, load.torque);
    ReactionsOnly(d);
    // Out-of-balance load on the free element, before damping.
    const double residual =
        (d.Elements().force.Get(1).norm() + d.Elements().torque.Get(1).norm() / L) / loadScale;
    CundallDamping(d, 0.7);
    Integrate(d);
    Clamp(d, 0);
    // Converged: out-of-balance below 1e-8 of the load and the tip moving by less than 1e-10 of
    // its displacement per step. (Tighter is not reachable: the round-off of the positions,
    // 1e-18 m, times the axial stiffness E S/L is 1e-9 of the smallest load here.)
    const Vector3d u = DisplacementOf(d, 1), theta = RotationOf(d, 1);
    const double motion = d.timeStep * (d.Elements().velocity.Get(1).norm() +
                                        L * d.Elements().angularVelocity.Get(1).norm());
    if (residual < 1e-8 && motion < 1e-10 * (u.norm() + L * theta.norm())) {
      r.steps = s + 1;
      r.converged = true;
      break;
    }
  }
  r.displacement = DisplacementOf(d, 1);
  r.rotation = RotationOf(d, 1);
  return r;
}

// Superposed cantilever closed forms (beam along +x, element 0 clamped at x = 0):
//   axial        u_x = F_x L / (E S)
//   transverse   u_y = F_y L^3/(3EI) + M_z L^2/(2EI),    theta_z = F_y L^2/(2EI) + M_z L/(EI)
//                u_z = F_z L^3/(3EI) - M_y L^2/(2EI),    theta_y = -F_z L^2/(2EI) + M_y L/(EI)
//   torsion      theta_x = T L / (G Io)
// (a rotation +theta_y tilts the axis towards -z, hence the signs of the x-z plane).
void CantileverClosedForm(const TipLoad& load, Vector3d& u, Vector3d& theta) {
  using namespace cantilever;
  const Vector3d& F = load.force;
  const Vector3d& M = load.torque;
  u = Vector3d(F.x() * L / ES, F.y() * L * L * L / (3. * EI) + M.z() * L * L / (2. * EI),
               F.z() * L * L * L / (3. * EI) - M.y() * L * L / (2. * EI));
  theta = Vector3d(M.x() * L / GIo, -F.z() * L * L / (2. * EI) + M.y() * L / EI,
                   F.y() * L * L / (2. * EI) + M.z() * L / EI);
}

TEST(BeamTheory, OneBeamCantileverMatchesTheClosedFormsOnceConverged) {
  using namespace cantilever;
  const auto start = std::chrono::steady_clock::now();
  const double axialF = 1e-5 * ES;                     // strain 1e-5
  const double transverseF = 3. * EI * 1e-5 / (L * L); // tip deflection 1e-5 L
  const double moment = EI * 1e-5 / L;                 // tip rotation 1e-5
  const double torque = GIo * 1e-5 / L;                // twist 1e-5
  // Single loads: what remains after convergence is the geometric non-linearity of the law at
  // 1e-5 deformations (chord stretch, exact rotations): measured below 2e-6, tolerance 1e-5.
  // All loads at once (tolerance 1e-3, the brief's): the axial tension P stiffens the bending
  // response (beam-column effect, absent from linear theory), by about (2/5) P L^2/(EI) = 3.7e-4
  // of the deflection for P = 1e-5 E S here; measured 1.4e-4 on the generalised displacement.
  const TipLoad cases[] = {
      {"axial force", Vector3d(axialF, 0, 0), Vector3d::Zero(), 1e-5},
      {"transverse force y", Vector3d(0, transverseF, 0), Vector3d::Zero(), 1e-5},
      {"transverse force z", Vector3d(0, 0, -transverseF), Vector3d::Zero(), 1e-5},
      {"bending moment z", Vector3d::Zero(), Vector3d(0, 0, moment), 1e-5},
      {"bending moment y", Vector3d::Zero(), Vector3d(0, -moment, 0), 1e-5},
      {"torque", Vector3d::Zero(), Vector3d(torque, 0, 0), 1e-5},
      {"all at once", Vector3d(axialF, -0.7 * transverseF, 0.4 * transverseF),
       Vector3d(0.8 * torque, 0.3 * moment, -0.5 * moment), 1e-3},
  };
  std::printf("%-20s %8s %12s %12s\n", "load case", "steps", "err(u)", "err(theta)");
  for (const TipLoad& load : cases) {
    const double Tol = load.tolerance;
    Vector3d u, theta;
    CantileverClosedForm(load, u, theta);
    const StaticResult r = SolveCantilever(load);
    ASSERT_TRUE(r.converged) << load.name;
    // Errors relative to the generalised tip displacement |u| + L |theta| of the case, so that
    // components that theory puts at zero are held to the same standard.
    const double scale = u.norm() + L * theta.norm();
    const double errU = (r.displacement - u).norm() / scale;
    const double errTheta = L * (r.rotation - theta).norm() / scale;
    EXPECT_LT(errU, Tol) << load.name;
    EXPECT_LT(errTheta, Tol) << load.name;
    // And each non-zero closed-form component on its own (e.g. F L^3/(3EI) and F L^2/(2EI)).
    for (int c = 0; c < 3; ++c) {
      if (std::abs(u[c]) > 1e-3 * scale) {
        EXPECT_NEAR(r.displacement[c], u[c], Tol * std::abs(u[c])) << load.name << " u" << c;
      }
      if (std::abs(L * theta[c]) > 1e-3 * scale) {
        EXPECT_NEAR(r.rotation[c], theta[c], Tol * std::abs(theta[c]))
            << load.name << " theta" << c;
      }
    }
    std::printf("%-20s %8ld %12.3g %12.3g\n", load.name, r.steps, errU, errTheta);
  }
  std::printf("cantilever cases: %.2f s\n", Seconds(start));
}

// ------------------------------------------------------------------------------------------
// b. 1D chains (thesis §3.5; docs/decisions.md, 1D chains and the helical spring).
//
// N elements of radius R in a line, touching (centre spacing a = 2R), beams with E_mu = E_M,
// nu_mu = nu_M, r_mu = R (eq 3.19, RadiusRatio 1). Element 0 is clamped, a step load acts on
// element N-1 from t = 0, no damping.
//
// Length of the equivalent continuum: L = 2R (N - 1), the clamp-to-tip centre distance. This is
// the choice that makes the chain's statics exact: the beams run from centre to centre and the
// clamp holds the first centre, so the tip displacement under a static tip load is F L/(E S),
// F L^3/(3 E I) and T L/(G Io) with this L and no other. The density follows eq 3.18 with it,
// rho_mu = (3/4) rho_M L / (N R): the N spheres weigh as much as the cylinder of length L.
//
// What to expect of the discrete chain (derived here, and checked against the simulation):
// * Tension: a fixed-free chain of n = N-1 equal masses m and springs k = E S/a has
//   omega_1 = 2 sqrt(k/m) sin(pi / (2 (2n+1))) (modes u_j = sin(j pi/(2n+1))). With the mass
//   equality, m = rho_M S L / N, so T_chain / T_3.15 = pi sqrt((N-1)/N) / (4 (N-1) sin(pi/(4N-2))):
//   1.111 at N = 2, 1.011 at N = 5, 1.0007 at N = 20 (for dt -> 0; the test undoes velocity
//   Verlet's dispersion before comparing). The mass lost in the clamped element, a factor
//   (N-1)/N, and the tip's extra half element (a full m where a lumped rod puts m/2) cancel to
//   first order in 1/N: weighted by the mode shape, the tip half-element adds
//   (1/(2(N-1))) phi(L)^2/<phi^2> = 1/(N-1) to the modal mass (phi = sin(pi x/(2L))), and
//   (1 - 1/N)(1 + 1/(N-1)) = 1.
// * Bending: the same two effects do not cancel, because the cantilever's first mode weighs its
//   tip more, phi(L)^2/<phi^2> = 4: the modal mass is (1 - 1/N)(1 + 2/(N-1)) ~ 1 + 1/N of the
//   continuum's and the period ~1 + 1/(2N) of it (measured 2.67% at N = 20, 1.29% at N = 40).
//   The spheres' rotary inertia weighs little: 2e-4 of the period at N = 20.
// * Torsion: the same chain with torsional springs G Io/a and sphere inertias (2/5) m R^2, so
//   T_torsion / T_tension is exactly sqrt((2/5) R^2 (E S)/(G Io)) = sqrt(0.8 E/G) for every N
//   (for dt -> 0):
//   with the mass-equivalent density the torsion period tends to sqrt(12/15) = 0.894 of eq 3.17
//   (Appendix E, GAP-13: docs/decisions.md, 1D chains and the helical spring): a sphere's axial
//   inertia per unit length, (2/5) rho_mu (4/3) pi R^3 R^2 / (2R) = (4/5) (rho_M pi R^4 / 2), is
//   4/5 of the cylinder's. The inertia-equivalent density of eq E.7,
//   rho_D = (15/16) rho_M L/(N R), restores it: T_torsion/T_3.17 = T_tension/T_3.15.
// * Bending, the oracle: no closed form for the discrete chain; its exact first frequency is the
//   lowest generalised eigenvalue of the assembled Hermite beam stiffness (the standard
//   12EI/a^3 ... element, which is the linearised C.31) with lumped masses m and rotary
//   inertias (2/5) m R^2.
//   The continuum reference is the clamped-free first mode T = (2 pi / 1.8751^2) L^2
//   sqrt(rho S/(E I)). The printed eq 3.16, (2 L^2/pi) sqrt(rho S/(E I)), is the pinned-pinned
//   period, 2.8 times shorter, and is not used (GAP-12: docs/decisions.md, 1D chains and the
//   helical spring).

namespace chain {
constexpr double E = 72.5e9, Nu = 0.17, RhoM = 2201., R = 1e-3; // silica, thesis Table 1.3
const Section Sec(R);
const double G = ShearModulus(E, Nu);
constexpr double MassEquivalent = 3. / 4., InertiaEquivalent = 15. / 16.; // eqs 3.18 and E.7
constexpr double Beta1 = 1.8751040687119611; // first root of cos(b) cosh(b) = -1
} // namespace chain

enum class Mode { Tension, Bending, Torsion };
const char* Name(Mode m) {
  return m == Mode::Tension ? "tension" : m == Mode::Bending ? "bending" : "torsion";
}

struct ChainSample {
  DiscreteDomain domain;
  double length = 0.; // L = 2R (N-1)
  double density = 0.;
};

ChainSample BuildChain(int n, double densityFactor) {
  using namespace chain;
  ChainSample c;
  c.length = 2. * R * (n - 1);
  c.density = densityFactor * RhoM * c.length / (n * R); // eq 3.18 (or E.7)
  for (int i = 0; i < n; ++i) c.domain.AddSphere(Vector3d(2. * R * i, 0., 0.), R, c.density);
  for (int i = 0; i + 1 < n; ++i)
    c.domain.MakeBeam(c.domain.AddBond(i, i + 1), E, Nu, 1., NoFailure); // eq 3.19
  return c;
}

// Period of the tip's oscillation about its static offset, in two stages.
// 1. Coarse: upward zero crossings; a crossing counts once the signal has been below -threshold
//    since the last one (hysteresis against ripple), its time is interpolated linearly between
//    steps, and the period is the least-squares slope of crossing time against crossing index.
//    Higher modes make the crossing times jitter (by up to 3e-3 of a period over ten periods in
//    tension, where the tip signal is nearly a triangle wave).
// 2. Fine: the frequency that maximises the Hann-windowed Fourier transform of the whole record,
//    searched within +-0.3 bin of the coarse estimate. The higher modes (from 3 omega_1 in
//    tension and torsion, 6.3 omega_1 in bending) and the image at -omega_1 lie 2K bins or more
//    away for K periods, where the window's sidelobes are below 1e-4: the peak is the first
//    mode's frequency (to 3e-6 of it with K = 5, 1e-6 with K = 10, measured).
struct PeriodMeter {
  double threshold;
  bool armed = true;
  double previous = 0.;
  std::vector<double> crossings = {};
  std::vector<double> samples = {}; // s(t_k), t_k = (k + 1) dt

  void Sample(double t, double dt, double s) {
    samples.push_back(s);
    if (s < -threshold) armed = true;
    if (armed && previous < 0. && s >= 0.) {
      crossings.push_back(t - dt * s / (s - previous));
      armed = false;
    }
    previous = s;
  }
  double CoarsePeriod() const {
    const std::size_t k = crossings.size();
    double mi = 0., mt = 0.;
    for (std::size_t i = 0; i < k; ++i) mi += i, mt += crossings[i];
    mi /= k, mt /= k;
    double num = 0., den = 0.;
    for (std::size_t i = 0; i < k; ++i) {
      num += (i - mi) * (crossings[i] - mt);
      den += (i - mi) * (i - mi);
    }
    return num / den;
  }
  // |sum_k w_k s_k exp(-i omega t_k)|^2 with the Hann window w over the record.
  double Power(double omega, double dt) const {
    const std::size_t n = samples.size();
    const std::complex<double> step = std::polar(1., -omega * dt);
    const std::complex<double> windowStep = std::polar(1., 2. * M_PI / (n - 1.));
    std::complex<double> phase = 1., window = 1., sum = 0.;
    for (std::size_t k = 0; k < n; ++k) {
      sum += (0.5 - 0.5 * window.real()) * samples[k] * phase;
      phase *= step;
      window *= windowStep;
    }
    return std::norm(sum);
  }
  double Period(double dt) const {
    const double coarse = 2. * M_PI / CoarsePeriod();
    const double bin = 2. * M_PI / (samples.size() * dt);
    double a = coarse - 0.3 * bin, b = coarse + 0.3 * bin; // golden-section search for the max
    const double g = 0.5 * (std::sqrt(5.) - 1.);
    double c = b - g * (b - a), d = a + g * (b - a);
    double pc = Power(c, dt), pd = Power(d, dt);
    for (int it = 0; it < 60 && b - a > 1e-12 * coarse; ++it) {
      if (pc > pd) {
        b = d, d = c, pd = pc;
        c = b - g * (b - a), pc = Power(c, dt);
      } else {
        a = c, c = d, pc = pd;
        d = a + g * (b - a), pd = Power(d, dt);
      }
    }
    return 4. * M_PI / (a + b);
  }
};

struct ChainRun {
  double period = 0., coarsePeriod = 0., dtRatio = 0.;
  long steps = 0;
};

// Step load on the tip, sized for a static tip response of 1e-6 (strain, L-relative deflection,
// or twist per length L), and the tip's period over `periods` oscillations.
ChainRun MeasureChain(ChainSample& c, Mode mode, int periods) {
  using namespace chain;
  DiscreteDomain& d = c.domain;
  const auto tip = static_cast<std::uint32_t>(d.ElementCount() - 1);
  const double L = c.length;
  Vector3d force = Vector3d::Zero(), torque = Vector3d::Zero();
  double offset = 0.; // exact static tip response of the chain
  const double level = 1e-6;
  switch (mode) {
  case Mode::Tension:
    force.x() = level * E * Sec.S;
    offset = force.x() * L / (E * Sec.S);
    break;
  case Mode::Bending:
    force.y() = 3. * E * Sec.I * level / (L * L);
    offset = force.y() * L * L * L / (3. * E * Sec.I);
    break;
  case Mode::Torsion:
    torque.x() = G * Sec.Io * level / L;
    offset = torque.x() * L / (G * Sec.Io);
    break;
  }
  d.timeStep = DynamicTimeStep(d);
  ChainRun run;
  run.dtRatio = d.timeStep / DEM::CriticalTimeStep::Compute(d);
  PeriodMeter meter{0.3 * offset};
  const long maxSteps = 50000000;
  while (static_cast<int>(meter.crossings.size()) <= periods && run.steps < maxSteps) {
    ResetLoads(d);
    d.Elements().force.Add(tip, force);
    d.Elements().torque.Add(tip, torque);
    ReactionsOnly(d);
    Integrate(d);
    Clamp(d, 0);
    ++run.steps;
    double s = 0.;
    switch (mode) {
    case Mode::Tension: s = DisplacementOf(d, tip).x(); break;
    case Mode::Bending: s = DisplacementOf(d, tip).y(); break;
    case Mode::Torsion: s = RotationOf(d, tip).x(); break;
    }
    meter.Sample(d.time, d.timeStep, s - offset);
  }
  EXPECT_GT(static_cast<int>(meter.crossings.size()), periods) << "no oscillation measured";
  run.coarsePeriod = meter.CoarsePeriod();
  run.period = meter.Period(d.timeStep);
  return run;
}

// Exact first-mode period of the discrete chain (independent of the DEM code: closed form for
// tension and torsion, textbook Hermite matrices and a dense eigensolver for bending), as
// velocity Verlet with step dt renders it: a linear mode of frequency omega is integrated
// exactly at Omega with sin(Omega dt / 2) = omega dt / 2 (1.5e-3 shorter at N = 2, 4e-6 at
// N = 20 in tension; our dt is 0.2 of the stability limit).
// Eigenvalues of a small symmetric matrix by cyclic Jacobi rotations (the textbook method, e.g.
// Golub & Van Loan §8.5): absolute accuracy ~1e-16 of the largest eigenvalue, i.e. better than
// 1e-8 relative on the lowest bending mode here.
std::vector<double> SymmetricEigenvalues(std::vector<std::vector<double>> a) {
  const std::size_t n = a.size();
  double norm = 0.;
  for (const auto& row : a)
    for (double v : row) norm += v * v;
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.;
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t q = p + 1; q < n; ++q) off += a[p][q] * a[p][q];
    if (off < 1e-32 * norm) break;
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t q = p + 1; q < n; ++q) {
        if (a[p][q] == 0.) continue;
        // Rotation by angle phi in the (p, q) plane that zeroes a[p][q]; t = tan(phi).
        const double theta = (a[q][q] - a[p][p]) / (2. * a[p][q]);
        const double t =
            (theta >= 0. ? 1. : -1.) / (std::abs(theta) + std::sqrt(theta * theta + 1.));
        const double c = 1. / std::sqrt(t * t + 1.), s = t * c;
        for (std::size_t k = 0; k < n; ++k) { // columns p, q
          const double kp = a[k][p], kq = a[k][q];
          a[k][p] = c * kp - s * kq;
          a[k][q] = s * kp + c * kq;
        }
        for (std::size_t k = 0; k < n; ++k) { // rows p, q
          const double pk = a[p][k], qk = a[q][k];
          a[p][k] = c * pk - s * qk;
          a[q][k] = s * pk + c * qk;
        }
      }
  }
  std::vector<double> lambda(n);
  for (std::size_t i = 0; i < n; ++i) lambda[i] = a[i][i];
  return lambda;
}

double DiscreteChainPeriod(const ChainSample& c, Mode mode, double dt) {
  auto verlet = [dt](double omega) { return 2. * M_PI / (2. / dt * std::asin(0.5 * omega * dt)); };
  using namespace chain;
  const int n = static_cast<int>(c.domain.ElementCount()) - 1; // free elements
  const double a = 2. * R;
  const double m = c.density * 4. / 3. * M_PI * R * R * R;
  // Sphere inertia, thesis eq D.8 as corrected (GAP-14: docs/decisions.md, Strain energy).
  const double j = 0.4 * m * R * R;
  if (mode != Mode::Bending) {
    const double k = mode == Mode::Tension ? E * Sec.S / a : G * Sec.Io / a;
    const double inertia = mode == Mode::Tension ? m : j;
    const double omega = 2. * std::sqrt(k / inertia) * std::sin(M_PI / (2. * (2. * n + 1.)));
    return verlet(omega);
  }
  // Degrees of freedom (v_i, theta_i) of elements 1..n; element 0 clamped.
  const double EI = E * Sec.I;
  Eigen::Matrix4d ke;
  ke << 12., 6. * a, -12., 6. * a, 6. * a, 4. * a * a, -6. * a, 2. * a * a, -12., -6. * a, 12.,
      -6. * a, 6. * a, 2. * a * a, -6. * a, 4. * a * a;
  ke *= EI / (a * a * a);
  std::vector<std::vector<double>> K(2 * n, std::vector<double>(2 * n, 0.));
  for (int e = 0; e < n; ++e) // element e joins nodes e and e+1; node 0 is the clamp
    for (int p = 0; p < 4; ++p)
      for (int q = 0; q < 4; ++q) {
        const int gp = 2 * (e - 1) + p, gq = 2 * (e - 1) + q;
        if (gp >= 0 && gq >= 0) K[gp][gq] += ke(p, q);
      }
  // Lumped (diagonal) mass: K phi = omega^2 M phi becomes the symmetric M^-1/2 K M^-1/2.
  std::vector<double> mass(2 * n);
  for (int i = 0; i < n; ++i) mass[2 * i] = m, mass[2 * i + 1] = j;
  for (int p = 0; p < 2 * n; ++p)
    for (int q = 0; q < 2 * n; ++q) K[p][q] /= std::sqrt(mass[p] * mass[q]);
  const std::vector<double> lambda = SymmetricEigenvalues(K);
  return verlet(std::sqrt(*std::min_element(lambda.begin(), lambda.end())));
}

// Continuum clamped-free first-mode periods: eqs 3.15 and 3.17, and the textbook bending
// period (GAP-12: docs/decisions.md, 1D chains and the helical spring), for the cylinder of
// length L with the material density rho_M.
double ContinuumPeriod(double L, Mode mode) {
  using namespace chain;
  switch (mode) {
  case Mode::Tension: return 4. * L * std::sqrt(RhoM / E); // eq 3.15
  case Mode::Torsion: return 4. * L * std::sqrt(RhoM / G); // eq 3.17
  case Mode::Bending:
    return 2. * M_PI / (Beta1 * Beta1) * L * L * std::sqrt(RhoM * Sec.S / (E * Sec.I));
  }
  return 0.;
}

struct ChainRow {
  int n;
  double ratio;       // T_DEM / T_continuum
  double discrete;    // T_DEM / T_discrete chain (fine estimate)
  double coarse;      // the same with the zero-crossing estimate
  double undispersed; // T_DEM with velocity Verlet's dispersion undone, / T_continuum
};

std::vector<ChainRow> ChainStudy(Mode mode, double densityFactor, const char* label) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<ChainRow> rows;
  long steps = 0;
  double dtRatio = 0.;
  std::printf("%s, %s density: N, T_DEM/T_theory, T_DEM/T_discrete - 1 (fine, crossings)\n",
              Name(mode), label);
  for (int n = 2; n <= 20; ++n) {
    ChainSample c = BuildChain(n, densityFactor);
    const ChainRun run = MeasureChain(c, mode, mode == Mode::Bending ? 5 : 10);
    steps += run.steps;
    dtRatio = std::max(dtRatio, run.dtRatio);
    const double discrete = DiscreteChainPeriod(c, mode, c.domain.timeStep);
    // Undo the integrator's dispersion on the measured mode: omega = (2/dt) sin(Omega dt/2).
    const double dt = c.domain.timeStep;
    const double omega = 2. / dt * std::sin(M_PI / run.period * dt);
    const double continuum = ContinuumPeriod(c.length, mode);
    rows.push_back({n, run.period / continuum, run.period / discrete, run.coarsePeriod / discrete,
                    2. * M_PI / omega / continuum});
    std::printf("  %2d  %8.5f  %+.2e  %+.2e\n", n, rows.back().ratio, rows.back().discrete - 1.,
                rows.back().coarse - 1.);
  }
  std::printf("  %ld steps, dt <= %.2f t_os, %.2f s\n", steps, dtRatio, Seconds(start));
  return rows;
}

double Error(const ChainRow& r) { return std::abs(r.ratio - 1.); }
const ChainRow& Row(const std::vector<ChainRow>& rows, int n) { return rows[n - 2]; }

// The DEM period equals the discrete chain's exact one as velocity Verlet renders it, to the
// precision of the windowed-Fourier estimate: measured below 3e-6 (the zero-crossing estimate
// alone is off by up to 3e-3), see the tables.
constexpr double DiscreteTol = 1e-5;

TEST(BeamTheory, ChainInTensionConvergesToEq315) {
  const auto rows = ChainStudy(Mode::Tension, chain::MassEquivalent, "mass-equivalent");
  for (const ChainRow& r : rows) EXPECT_NEAR(r.discrete, 1., DiscreteTol) << "N = " << r.n;
  EXPECT_LT(Error(Row(rows, 20)), Error(Row(rows, 5)));
  EXPECT_LT(Error(Row(rows, 5)), Error(Row(rows, 2)));
  // Closed form of the discrete chain once the integrator's dispersion is undone (see above):
  // pi sqrt((N-1)/N) / (4 (N-1) sin(pi/(4N-2))).
  for (int n : {2, 5, 20}) {
    const double closedForm =
        M_PI * std::sqrt((n - 1.) / n) / (4. * (n - 1.) * std::sin(M_PI / (4. * n - 2.)));
    EXPECT_NEAR(Row(rows, n).undispersed, closedForm, DiscreteTol) << "N = " << n;
  }
  EXPECT_LT(Error(Row(rows, 20)), 2e-3); // 0.065% closed form, measured 0.056%
}

TEST(BeamTheory, ChainInBendingConvergesToTheClampedFreePeriod) {
  const auto rows = ChainStudy(Mode::Bending, chain::MassEquivalent, "mass-equivalent");
  for (const ChainRow& r : rows) EXPECT_NEAR(r.discrete, 1., DiscreteTol) << "N = " << r.n;
  EXPECT_LT(Error(Row(rows, 20)), Error(Row(rows, 5)));
  EXPECT_LT(Error(Row(rows, 5)), Error(Row(rows, 2)));
  EXPECT_LT(Error(Row(rows, 20)), 0.03); // measured 2.67%, see the table
  // Against the printed eq 3.16 (the pinned-pinned period) the chain would sit at 2.8 x.
  const double printed316 = 2. / M_PI, clampedFree = 2. * M_PI / (chain::Beta1 * chain::Beta1);
  EXPECT_GT(Row(rows, 20).ratio * clampedFree / printed316, 2.7);
}

TEST(BeamTheory, ChainInTorsionTendsToSqrtTwelveFifteenthsWithMassEquivalentDensity) {
  const auto tension = ChainStudy(Mode::Tension, chain::MassEquivalent, "mass-equivalent");
  const auto mass = ChainStudy(Mode::Torsion, chain::MassEquivalent, "mass-equivalent");
  const auto inertia = ChainStudy(Mode::Torsion, chain::InertiaEquivalent, "inertia-equivalent");
  // Appendix E, eq E.8 corrected (GAP-13: docs/decisions.md, 1D chains and the helical spring).
  const double limit = std::sqrt(12. / 15.);
  for (const ChainRow& r : mass) EXPECT_NEAR(r.discrete, 1., DiscreteTol) << "N = " << r.n;
  for (const ChainRow& r : inertia) EXPECT_NEAR(r.discrete, 1., DiscreteTol) << "N = " << r.n;
  // Appendix E: the constant ~10.6% deficit with the mass-equivalent density ...
  EXPECT_NEAR(Row(mass, 20).ratio, limit, 0.02 * limit);
  // ... removed by the inertia-equivalent density (E.7).
  EXPECT_NEAR(Row(inertia, 20).ratio, 1., 0.02);
  // Sharper: both torsion chains are the tension chain with other constants, so at every N the
  // torsion ratio is sqrt(12/15) (mass) or 1 (inertia) times the tension ratio, once velocity
  // Verlet's dispersion (different for the two, as omega dt differs) is undone.
  for (int n = 2; n <= 20; ++n) {
    EXPECT_NEAR(Row(mass, n).undispersed / Row(tension, n).undispersed, limit, 2. * DiscreteTol)
        << n;
    EXPECT_NEAR(Row(inertia, n).undispersed / Row(tension, n).undispersed, 1., 2. * DiscreteTol)
        << n;
  }
}

// ------------------------------------------------------------------------------------------
// c. Helical spring (thesis Appendix C.6, Table C.1).
//
// Wire: beams with E = 1e9 Pa, nu = 0.3, radius R_p = 5 mm; winding radius R_e = 40 mm, 6.5
// active coils, pitch 20 mm (not given by the thesis; helix angle 4.5 deg). The helix is a
// polygon of `perCoil` straight beams per coil between elements on the winding circle, each of
// radius half the centre spacing (neighbours touch along the wire), RadiusRatio = R_p / that
// radius. No contact detection runs, so elements of successive coils may overlap freely.
// DE1 (the first vertex) is clamped. The spring mass M_R = 0.0345575 kg is shared equally by the
// vertices.
//
// Load path: eq C.33 is the stiffness for an axial force on the spring's axis. The end mass M_2
// therefore sits on the axis, joined to the last vertex by a radial arm beam (like a spring's
// end hook) of radius 2 R_p (16x stiffer in bending than the wire: 0.04% of the compliance).
// M_2 is guided: it slides along the axis without rotating (x, y and orientation held), so the
// axial oscillation is a single-degree-of-freedom one and does not mix with the spring's lateral
// (column) modes, which are softer (~41 N/m) than the axial one.
//
// Independent oracle: the chain is statically determinate, so its stiffness at the end mass is
// the inverse of the 6x6 compliance given by the complementary energy of the beams,
//   C_ij = sum over beams of int [N_i N_j/(E S) + Mt_i Mt_j/(G Io) + Mb_i.Mb_j/(E I)] ds,
// for unit loads i, j at the end mass (forces and moments) carried to each section; the
// Euler-Bernoulli beam of the DEM has exactly this compliance. The guided mass sees k = [C^-1]_zz.
// The spring mass adds to M_2 its Rayleigh share, close to M_R/3.
//
// What the oracle says about GAP-28 (docs/decisions.md, 1D chains and the helical spring): a
// polygon of p beams per coil inscribed in the winding circle holds the wire at lever arms
// R_e cos(pi/p) < R_e from the axis, and chords are shorter than arcs, so its torsional
// compliance is cos^2(pi/p) sinc(pi/p) of the helix's (plus a little bending of the chords,
// whose ends lie off the load's lever): k(4) = 255,
// k(8) = 166, k(10) = 158.2, k(16) = 149.8, k(32) = 145.9 N/m against C.33's 144.5. Table C.1's
// M_R = 0.0345575 kg is exactly 66 spheres of radius R_p and density 1000, i.e. 65 beams on 6.5
// coils: 10 per coil, whose polygon gives the thesis's 158.2 N/m. The thesis's k is right for its
// discretisation; C.33 is the limit of many elements per coil (+0.10% here, the residue of the
// 4.5 deg helix angle, of holding M_2's rotation and of the arm).

namespace spring {
constexpr double E = 1e9, Nu = 0.3, WireRadius = 0.005, WindingRadius = 0.04, Coils = 6.5,
                 Pitch = 0.02, SpringMass = 0.0345575, UnitEndMass = 4.18879,
                 ArmRadius = 2. * WireRadius;
const double G = ShearModulus(E, Nu);
// eq C.33, k = G d^4 / (8 D^3 n), d = 2 R_p, D = 2 R_e: 144.46 N/m.
const double TheoryStiffness =
    G * std::pow(2. * WireRadius, 4) / (8. * std::pow(2. * WindingRadius, 3) * Coils);
} // namespace spring

struct Helix {
  std::vector<Vector3d> vertices; // on the winding circle, vertex 0 clamped
  Vector3d end;                   // the end mass, on the axis at the last vertex's height
  double vertexRadius = 0.;
};

Helix HelixGeometry(int perCoil) {
  using namespace spring;
  Helix h;
  const int segments = static_cast<int>(std::lround(Coils * perCoil));
  for (int i = 0; i <= segments; ++i) {
    const double phi = 2. * M_PI * i / perCoil;
    h.vertices.emplace_back(WindingRadius * std::cos(phi), WindingRadius * std::sin(phi),
                            Pitch * phi / (2. * M_PI));
  }
  h.end = Vector3d(0., 0., h.vertices.back().z());
  h.vertexRadius = 0.5 * (h.vertices[1] - h.vertices[0]).norm();
  return h;
}

// Complementary-energy stiffness [C^-1]_zz of the guided end mass (see above).
double PolygonHelixStiffness(const Helix& h) {
  using namespace spring;
  struct Beam {
    Vector3d a, b;
    double radius;
  };
  std::vector<Beam> beams;
  for (std::size_t i = 0; i + 1 < h.vertices.size(); ++i)
    beams.push_back({h.vertices[i], h.vertices[i + 1], WireRadius});
  beams.push_back({h.vertices.back(), h.end, ArmRadius});
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  for (const Beam& beam : beams) {
    const Section sec(beam.radius);
    const double l = (beam.b - beam.a).norm();
    const Vector3d t = (beam.b - beam.a) / l;
    // Unit load i at the end mass: section moment m(s) = m0 + s dm along the beam, axial force N.
    Vector3d m0[6], dm[6];
    double axial[6];
    for (int i = 0; i < 6; ++i) {
      const Vector3d e = Vector3d::Unit(i % 3);
      if (i < 3) {
        m0[i] = (h.end - beam.a).cross(e);
        dm[i] = -t.cross(e);
        axial[i] = t.dot(e);
      } else {
        m0[i] = e;
        dm[i] = Vector3d::Zero();
        axial[i] = 0.;
      }
    }
    auto bend = [&t](const Vector3d& v) { return v - v.dot(t) * t; };
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        double c = axial[i] * axial[j] * l / (E * sec.S);
        c += m0[i].dot(t) * m0[j].dot(t) * l / (G * sec.Io); // dm . t = 0: constant twist moment
        const Vector3d a1 = bend(m0[i]), b1 = bend(dm[i]), a2 = bend(m0[j]), b2 = bend(dm[j]);
        c += (a1.dot(a2) * l + 0.5 * (a1.dot(b2) + b1.dot(a2)) * l * l +
              b1.dot(b2) * l * l * l / 3.) /
             (E * sec.I);
        C(i, j) += c;
      }
  }
  // [C^-1]_zz: the z component of the solution of C x = e_z (C is symmetric positive definite).
  return C.llt().solve(Eigen::Matrix<double, 6, 1>::Unit(2))(2);
}

struct SpringRun {
  double stiffness = 0.; // eq C.35, k = (2 pi / T)^2 M_2
  double period = 0.;
  long steps = 0;
  int elements = 0;
  double dtRatio = 0.; // dt / t_os
};

// Impulse on the end mass (velocity v0 along the axis at t = 0, amplitude ~1e-4 m), then the
// period from the first downward zero crossing (T/2) and, if asked, the next upward one (T).
SpringRun MeasureSpring(int perCoil, int n, bool fullPeriod) {
  using namespace spring;
  const Helix h = HelixGeometry(perCoil);
  DiscreteDomain d;
  const double vertexVolume = 4. / 3. * M_PI * std::pow(h.vertexRadius, 3);
  const double vertexDensity = SpringMass / h.vertices.size() / vertexVolume;
  for (const Vector3d& p : h.vertices) d.AddSphere(p, h.vertexRadius, vertexDensity);
  const double endRadius = WindingRadius - h.vertexRadius; // touches the last vertex
  const double endMass = UnitEndMass * n;
  const auto end =
      d.AddSphere(h.end, endRadius, endMass / (4. / 3. * M_PI * std::pow(endRadius, 3)));
  for (std::uint32_t i = 0; i + 2 < d.ElementCount(); ++i)
    d.MakeBeam(d.AddBond(i, i + 1), E, Nu, WireRadius / h.vertexRadius, NoFailure);
  d.MakeBeam(d.AddBond(end - 1, end), E, Nu, ArmRadius / (0.5 * (h.vertexRadius + endRadius)),
             NoFailure);
  EXPECT_NEAR(d.Elements().mass[end], endMass, 1e-12 * endMass);
  d.timeStep = DynamicTimeStep(d);
  const double omegaGuess = std::sqrt(TheoryStiffness / endMass);
  const double v0 = 1e-4 * omegaGuess;
  d.Elements().velocity.Set(end, Vector3d(0., 0., v0));
  SpringRun run;
  run.elements = static_cast<int>(d.ElementCount());
  run.dtRatio = d.timeStep / DEM::CriticalTimeStep::Compute(d);
  double previous = 0., halfPeriod = 0.;
  const long maxSteps = 100000000;
  for (long s = 0; s < maxSteps; ++s) {
    ResetLoads(d);
    ReactionsOnly(d);
    Integrate(d);
    Clamp(d, 0);
    // Guide: the end mass keeps x, y and its orientation.
    DEM::ElementArrays& e = d.Elements();
    e.position.x[end] = e.initialPosition.x[end];
    e.position.y[end] = e.initialPosition.y[end];
    e.velocity.x[end] = e.velocity.y[end] = e.acceleration.x[end] = e.acceleration.y[end] = 0.;
    e.orientation.Set(end, e.initialOrientation.Get(end));
    e.angularVelocity.Set(end, Vector3d::Zero());
    e.angularAcceleration.Set(end, Vector3d::Zero());
    const double z = e.position.z[end] - e.initialPosition.z[end];
    const double t = d.time; // z is the position at time d.time
    if (halfPeriod == 0. && previous > 0. && z <= 0.) {
      halfPeriod = t - d.timeStep * z / (z - previous);
      if (!fullPeriod) {
        run.period = 2. * halfPeriod;
        run.steps = s + 1;
        break;
      }
    } else if (halfPeriod > 0. && previous < 0. && z >= 0.) {
      run.period = t - d.timeStep * z / (z - previous);
      run.steps = s + 1;
      break;
    }
    previous = z;
  }
  EXPECT_GT(run.period, 0.) << "no oscillation measured";
  run.stiffness = std::pow(2. * M_PI / run.period, 2) * endMass; // eq C.35
  return run;
}

// The helix runs take 2.6 million steps, ~35 s of CPU in Release; an unoptimised build (Debug,
// contracts on) is ~10x slower (measured on the chains), so it skips them.
bool SkipUnoptimised() {
#ifdef NDEBUG
  return false;
#else
  return true;
#endif
}

TEST(BeamTheory, HelicalSpringStiffnessIsIndependentOfTheEndMass) {
  if (SkipUnoptimised()) GTEST_SKIP() << "millions of steps: run it in an optimised build";
  using namespace spring;
  const auto start = std::chrono::steady_clock::now();
  const int perCoil = 10; // the thesis's discretisation (65 beams, see above)
  const Helix h = HelixGeometry(perCoil);
  const double oracle = PolygonHelixStiffness(h);
  std::printf("helix, %d beams per coil: oracle k = %.3f N/m, eq C.33 %.3f N/m\n", perCoil, oracle,
              TheoryStiffness);
  std::printf("  n   M_2 (kg)   T (s)     k (N/m)   k (1 + M_R/(3 M_2)) / oracle - 1\n");
  double kMin = 1e300, kMax = 0.;
  long steps = 0;
  for (int n = 1; n <= 10; ++n) {
    const SpringRun run = MeasureSpring(perCoil, n, false);
    steps += run.steps;
    kMin = std::min(kMin, run.stiffness);
    kMax = std::max(kMax, run.stiffness);
    const double endMass = UnitEndMass * n;
    // Rayleigh: the spring moving with the end mass's static profile adds ~M_R/3.
    const double corrected = run.stiffness * (1. + SpringMass / (3. * endMass));
    std::printf("  %2d  %7.3f  %7.4f  %9.3f  %+.2e\n", n, endMass, run.period, run.stiffness,
                corrected / oracle - 1.);
    EXPECT_NEAR(corrected, oracle, 5e-4 * oracle) << "n = " << n;
  }
  // (1) Table C.2's invariance: k independent of M_2 to 0.5% (the spring-mass share M_R/(3 M_2)
  // alone makes 0.25% between n = 1 and n = 10).
  EXPECT_LT((kMax - kMin) / kMin, 5e-3);
  // GAP-28 (docs/decisions.md, 1D chains and the helical spring): with 10 beams per coil the
  // DEM spring is the thesis's ~158.2 N/m, 9.5% above C.33.
  EXPECT_NEAR(kMax, 158.2, 0.01 * 158.2);
  std::printf("  spread %.3f%%, %ld steps, %.2f s\n", 100. * (kMax - kMin) / kMin, steps,
              Seconds(start));
}

TEST(BeamTheory, HelicalSpringConvergesToEqC33WithElementsPerCoil) {
  if (SkipUnoptimised()) GTEST_SKIP() << "millions of steps: run it in an optimised build";
  using namespace spring;
  const auto start = std::chrono::steady_clock::now();
  std::printf("helix, n = 1: beams/coil, elements, k_DEM, k_oracle, k_DEM/k_C33 - 1\n");
  const int perCoil[] = {4, 8, 16, 32};
  std::vector<double> errors;
  for (int nc : perCoil) {
    const SpringRun run = MeasureSpring(nc, 1, false);
    const double oracle = PolygonHelixStiffness(HelixGeometry(nc));
    const double corrected = run.stiffness * (1. + SpringMass / (3. * UnitEndMass));
    errors.push_back(run.stiffness / TheoryStiffness - 1.);
    std::printf("  %3d  %4d  %8.3f  %8.3f  %+.4f   (%ld steps, dt = %.2f t_os)\n", nc, run.elements,
                run.stiffness, oracle, errors.back(), run.steps, run.dtRatio);
    EXPECT_NEAR(corrected, oracle, 5e-4 * oracle) << nc << " beams per coil";
  }
  for (std::size_t i = 1; i < errors.size(); ++i)
    EXPECT_LT(std::abs(errors[i]), std::abs(errors[i - 1]));
  EXPECT_LT(std::abs(errors.back()), 0.01); // measured +0.70% at 32 beams per coil
  // The limit of the polygon (oracle with 1024 beams per coil) is C.33 to within 0.2%: what
  // remains is the helix angle and the held rotation of the end mass.
  const double limit = PolygonHelixStiffness(HelixGeometry(1024));
  EXPECT_NEAR(limit, TheoryStiffness, 2e-3 * TheoryStiffness);
  std::printf("  oracle limit (1024 beams per coil) %.3f N/m; %.2f s\n", limit, Seconds(start));
}

} // namespace
