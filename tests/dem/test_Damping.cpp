// Viscous damping of eq 4.8 (Table 4.3) against the damped oscillator: the logarithmic
// decrement of a mode of damping ratio alpha is 2 pi alpha / sqrt(1 - alpha^2).
#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace {

using DEM::DiscreteDomain;
using Eigen::Vector3d;

constexpr double R = 1e-3, Rho = 2500., E = 7e10, Nu = 0.25, Ratio = 0.6, Alpha = 0.01;

DiscreteDomain Beam(double alpha) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), R, Rho);
  d.AddSphere(Vector3d(2. * R, 0., 0.), R, Rho);
  d.SetBondLaw(d.AddBond(0, 1), "Beam", {E, Ratio, Nu, 0., alpha});
  return d;
}

// Integrates `steps` steps of dt and returns the successive local maxima of coordinate().
std::vector<double> Peaks(DiscreteDomain& d, double dt, int steps,
                          const std::function<double(const DiscreteDomain&)>& coordinate) {
  d.timeStep = dt;
  std::vector<double> peaks;
  double before = 0., now = coordinate(d);
  for (int s = 0; s < steps; ++s) {
    d.Elements().force.Fill(0.);
    d.Elements().torque.Fill(0.);
    DEM::BondUpdate::Apply(d, {});
    DEM::VelocityVerlet::IntegrateLinear(d);
    DEM::VelocityVerlet::IntegrateAngular(d);
    const double next = coordinate(d);
    if (s > 0 && now > before && now >= next) peaks.push_back(now);
    before = now, now = next;
  }
  return peaks;
}

// Mean logarithmic decrement over the recorded peaks.
double Decrement(const std::vector<double>& peaks) {
  EXPECT_GE(peaks.size(), 10u);
  return std::log(peaks.front() / peaks.back()) / double(peaks.size() - 1);
}

const double Expected = 2. * M_PI * Alpha / std::sqrt(1. - Alpha * Alpha);

// The axial mode: reduced mass m/2 on E S / L0, and its coordinate, the elongation.
double AxialPeriod(const DiscreteDomain& d) {
  const double m = d.Elements().mass[0], area = M_PI * std::pow(Ratio * R, 2);
  return 2. * M_PI * std::sqrt(0.5 * m / (E * area / (2. * R)));
}
double Elongation(const DiscreteDomain& s) {
  return (s.Elements().position.Get(1) - s.Elements().position.Get(0)).norm() - 2. * R;
}

TEST(BeamDamping, AxialModeDecaysWithTheDampingRatio) {
  DiscreteDomain d = Beam(Alpha);
  d.Elements().velocity.Set(0, Vector3d(-1e-3, 0., 0.));
  d.Elements().velocity.Set(1, Vector3d(1e-3, 0., 0.));
  const double period = AxialPeriod(d);
  const double measured = Decrement(Peaks(d, period / 400., 400 * 20, Elongation));
  EXPECT_NEAR(measured, Expected, 0.02 * Expected) << "decrement " << measured;
}

TEST(BeamDamping, RelativeBendingRotationDecaysWithTheDampingRatio) {
  // The antisymmetric bending mode: the ends turn opposite ways about z, nothing translates;
  // each sphere obeys I phi'' = -(2 E I_beam / L0) phi.
  DiscreteDomain d = Beam(Alpha);
  d.Elements().angularVelocity.Set(0, Vector3d(0., 0., 1e-2));
  d.Elements().angularVelocity.Set(1, Vector3d(0., 0., -1e-2));
  const double inertia = d.Elements().inertia[0];
  const double beamInertia = M_PI * std::pow(Ratio * R, 4) / 4.;
  const double period = 2. * M_PI * std::sqrt(inertia / (2. * E * beamInertia / (2. * R)));
  const auto turn = [](const DiscreteDomain& s) {
    const Eigen::Quaterniond q = s.Elements().orientation.Get(0);
    return 2. * std::atan2(q.z(), q.w());
  };
  const double measured = Decrement(Peaks(d, period / 400., 400 * 20, turn));
  EXPECT_NEAR(measured, Expected, 0.02 * Expected) << "decrement " << measured;
  EXPECT_LT(d.Elements().position.Get(1).y(), 1e-9 * R); // the mode stays a pure rotation
}

TEST(BeamDamping, UndampedBeamKeepsItsAmplitude) {
  DiscreteDomain d = Beam(0.);
  d.Elements().velocity.Set(1, Vector3d(1e-3, 0., 0.));
  const double period = AxialPeriod(d);
  EXPECT_LT(std::abs(Decrement(Peaks(d, period / 400., 400 * 20, Elongation))), 1e-3 * Expected);
}

TEST(BeamDamping, ADampingRatioWrittenBetweenStepsTakesEffect) {
  // The beam law caches whether any bond is damped; a column written after the first steps
  // must still reach the next pass.
  DiscreteDomain d = Beam(0.);
  d.Elements().velocity.Set(0, Vector3d(-1e-3, 0., 0.));
  d.Elements().velocity.Set(1, Vector3d(1e-3, 0., 0.));
  const double period = AxialPeriod(d);
  EXPECT_LT(std::abs(Decrement(Peaks(d, period / 400., 400 * 12, Elongation))), 1e-3 * Expected);
  DEM::BondArrays& b = d.Bonds();
  b.laws.Get(b.law[0]).Column(DEM::BeamLaw::DampingRatio)[0] = Alpha;
  const double measured = Decrement(Peaks(d, period / 400., 400 * 20, Elongation));
  EXPECT_NEAR(measured, Expected, 0.02 * Expected) << "decrement " << measured;
}

TEST(BeamDamping, AMassChangedBetweenStepsChangesTheDamping) {
  // The damping coefficient c = 2 alpha sqrt(K m1 m2 / (m1 + m2)) is cached per bond; a density
  // set after the first steps (mass x 4) must reach it: the mode keeps its damping ratio.
  DiscreteDomain d = Beam(Alpha);
  d.Elements().velocity.Set(0, Vector3d(-1e-3, 0., 0.));
  d.Elements().velocity.Set(1, Vector3d(1e-3, 0., 0.));
  Peaks(d, AxialPeriod(d) / 400., 400 * 4, Elongation);
  for (std::uint32_t i = 0; i < 2; ++i) d.SetDensity(i, 4. * d.Elements().mass[i] /
                                                      (4. / 3. * M_PI * std::pow(R, 3)));
  const double period = AxialPeriod(d);
  const double measured = Decrement(Peaks(d, period / 400., 400 * 20, Elongation));
  EXPECT_NEAR(measured, Expected, 0.02 * Expected) << "decrement " << measured;
}

} // namespace
