// The Couette drag of the lapping fluid (thesis eqs 4.9-4.12) against its closed forms.
#include "GranOO/DEM/CouetteDrag.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using DEM::CouetteDrag;
using DEM::DiscreteDomain;
using Eigen::Vector3d;

constexpr double Radius = 5e-6, Density = 2200., Viscosity = 1e-3, Film = 40e-6;
constexpr double ToolSpeed = 0.3, Height = 10e-6;

// A sphere at rest at Height above a tool plane y = 0 that slides at ToolSpeed along x; the
// fluid acts on the sphere alone for `steps` steps of dt.
DiscreteDomain Drift(const DEM::CouetteDragOptions& options, double dt, int steps) {
  DiscreteDomain d;
  const std::uint32_t tool = d.AddPlane(Vector3d::Zero(), Vector3d::UnitY());
  d.AddSphere(Vector3d(0, Height, 0), Radius, Density);
  d.Elements().velocity.Set(tool, Vector3d(ToolSpeed, 0, 0));
  d.timeStep = dt;
  for (int s = 0; s < steps; ++s) {
    d.Elements().force.Fill(0.);
    d.Elements().torque.Fill(0.);
    CouetteDrag::Apply(d, {1}, tool, Film, options);
    DEM::VelocityVerlet::IntegrateLinear(d);
    DEM::VelocityVerlet::IntegrateAngular(d);
  }
  return d;
}

TEST(CouetteDrag, VelocityAndSpinRelaxToTheFlow) {
  // m dv/dt = 8 pi eta R (v_f - v): v(t) = v_f (1 - exp(-t / tau)), tau = m / (8 pi eta R),
  // v_f = v_t (1 - y / e_f) (eqs 4.9, 4.11). Spin: I dw/dt = 8 pi eta R^3 (w_f - w), I =
  // 2/5 m R^2: w(t) = w_f (1 - exp(-t / tau_r)), tau_r = m / (20 pi eta R), w_f = v_t / e_f
  // about +z (eqs 4.10, 4.12). dt = tau_r / 2000; tolerance 1e-4 of the final values.
  const double m = Density * 4. / 3. * M_PI * std::pow(Radius, 3);
  const double tau = m / (8. * M_PI * Viscosity * Radius), tauSpin = m / (20. * M_PI * Viscosity * Radius);
  const double flow = ToolSpeed * (1. - Height / Film), spin = ToolSpeed / Film;
  DEM::CouetteDragOptions options;
  options.viscosity = Viscosity;
  const double dt = tauSpin / 2000.;
  for (const int steps : {500, 2000, 8000}) {
    const DiscreteDomain d = Drift(options, dt, steps);
    const double t = (steps - 1) * dt; // the velocity Verlet velocity lags its position
    const Vector3d v = d.Elements().velocity.Get(1), w = d.Elements().angularVelocity.Get(1);
    EXPECT_NEAR(v.x(), flow * (1. - std::exp(-t / tau)), 1e-4 * flow) << t;
    EXPECT_NEAR(w.z(), spin * (1. - std::exp(-t / tauSpin)), 1e-4 * spin) << t;
    // Only the x force and the z torque act (thesis: "only the X actions").
    EXPECT_LT(std::hypot(v.y(), v.z()), 1e-12 * flow);
    EXPECT_LT(std::hypot(w.x(), w.y()), 1e-12 * spin);
  }
}

TEST(CouetteDrag, CoefficientsAreOptions) {
  // Stokes's 6 pi instead of 8 pi (GAP-20) lengthens tau by 8/6; half the vorticity halves w_f.
  const double m = Density * 4. / 3. * M_PI * std::pow(Radius, 3);
  DEM::CouetteDragOptions stokes;
  stokes.viscosity = Viscosity;
  stokes.forceCoefficient = 6.;
  stokes.vorticityFactor = 0.5;
  const double tau = m / (6. * M_PI * Viscosity * Radius);
  const double flow = ToolSpeed * (1. - Height / Film);
  const double dt = tau / 4000.;
  const DiscreteDomain d = Drift(stokes, dt, 4001);
  EXPECT_NEAR(d.Elements().velocity.x[1], flow * (1. - std::exp(-1.)), 1e-4 * flow);
  const double tauSpin = m / (20. * M_PI * Viscosity * Radius);
  EXPECT_NEAR(d.Elements().angularVelocity.z[1],
              0.5 * ToolSpeed / Film * (1. - std::exp(-dt * 4000 / tauSpin)),
              1e-4 * ToolSpeed / Film);
}

TEST(CouetteDrag, NeedsAPlaneToolAndAFilm) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), Radius, Density);
  d.AddSphere(Vector3d(1e-3, 0, 0), Radius, Density);
  DEM::CouetteDragOptions options;
  options.viscosity = Viscosity;
  EXPECT_THROW(CouetteDrag::Apply(d, {1}, 0, Film, options), Util::Error); // not a plane
  const std::uint32_t tool = d.AddPlane(Vector3d::Zero(), Vector3d::UnitY());
  EXPECT_THROW(CouetteDrag::Apply(d, {1}, tool, 0., options), Util::Error);
}

} // namespace

namespace {

// The largest error of v(t) against v_f (1 - exp(-t / tau)) over 3 tau, with dt = tau / n.
double DriftError(double n) {
  const double m = Density * 4. / 3. * M_PI * std::pow(Radius, 3);
  const double tau = m / (8. * M_PI * Viscosity * Radius);
  const double flow = ToolSpeed * (1. - Height / Film);
  DiscreteDomain d;
  const std::uint32_t tool = d.AddPlane(Vector3d::Zero(), Vector3d::UnitY());
  d.AddSphere(Vector3d(0, Height, 0), Radius, Density);
  d.Elements().velocity.Set(tool, Vector3d(ToolSpeed, 0, 0));
  d.timeStep = tau / n;
  DEM::CouetteDragOptions options;
  options.viscosity = Viscosity;
  double worst = 0.;
  for (int s = 0; s < 3 * n; ++s) {
    d.Elements().force.Fill(0.);
    CouetteDrag::Apply(d, {1}, tool, Film, options);
    DEM::VelocityVerlet::IntegrateLinear(d);
    const double exact = flow * (1. - std::exp(-s * d.timeStep / tau));
    worst = std::max(worst, std::abs(d.Elements().velocity.x[1] - exact));
  }
  return worst / flow;
}

TEST(CouetteDrag, IsIntegratedToSecondOrder) {
  // The drag reads the velocity predicted at the time of the force, v + dt a: halving dt
  // divides the error by about 4 (by 2 with v or v + dt/2 a; docs/decisions.md "Damping").
  const double coarse = DriftError(100.), fine = DriftError(200.);
  EXPECT_LT(coarse, 3e-5);
  EXPECT_GT(coarse / fine, 3.5) << coarse << " " << fine;
}

} // namespace
