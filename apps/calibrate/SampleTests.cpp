#include "SampleTests.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/GaugeSection.hpp"
#include "GranOO/DEM/StaticFailure.hpp"
#include "GranOO/DEM/StaticSolver.hpp"
#include "GranOO/DEM/TensionElasticity.hpp"
#include "GranOO/DEM/TensionSpecimen.hpp"
#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>

namespace Calibrate {

namespace {

const char* const MinSet = "xMin";
const char* const MaxSet = "xMax";
const char* const RadiusSet = "radius";

std::vector<std::uint32_t> Indices(const DEM::ElementSet& set) {
  return std::vector<std::uint32_t>(set.begin(), set.end());
}

} // namespace

SampleTests::SampleTests(const std::string& path, ElasticEnds ends)
    : sample_(DEM::DomainFile::Load(path)), ends_(ends) {
  const auto has = [&](const char* set) {
    return sample_.HasElementSet(set) && !sample_.GetElementSet(set).Empty();
  };
  const bool box = has("yMin") && has("yMax") && has("zMin") && has("zMax");
  if (!has(MinSet) || !has(MaxSet) || !(has(RadiusSet) || box))
    throw Util::Error("the sample '" + path + "' has not the face sets of a cylinder (xMin, xMax, "
                          "radius) or of a box (xMin ... zMax) along X",
                      {}, "cook it with 'cooker cylinder' or 'cooker box'");
  if (sample_.BondCount() == 0)
    throw Util::Error("the sample '" + path + "' has no bonds", {},
                      "cook it with the cooker (every contact gets a bond)");
  xMin_ = Indices(sample_.GetElementSet(MinSet));
  xMax_ = Indices(sample_.GetElementSet(MaxSet));
  specimen_ = DEM::TensionSpecimen::Compute(sample_, true);
  DEM::GaugeSection::Measure(sample_, specimen_); // throws now for a sample too short for it
}

DEM::DiscreteDomain SampleTests::Prepared(const MicroParameters& micro, bool gripped) const {
  DEM::DiscreteDomain d = sample_;
  const DEM::ElementArrays& e = d.Elements();
  const DEM::BondArrays& b = d.Bonds();
  // The grips: beams whose mid-point lies in the outer quarter of the length at either end
  // cannot break (FailureStress 0, the same stiffness), so that the crack starts between the
  // extensometer's slabs, in the gauge section whose E_M and nu_M are calibrated, not in the
  // face layers, where the imposed displacements concentrate the stress (docs/decisions.md,
  // "Gauge section").
  const double lower = specimen_.axisOrigin.x() + 0.25 * specimen_.length;
  const double upper = specimen_.axisOrigin.x() + 0.75 * specimen_.length;
  for (std::uint32_t i = 0; i < d.BondCount(); ++i) {
    if (b.broken[i]) continue;
    const double x = 0.5 * (e.initialPosition.x[b.first[i]] + e.initialPosition.x[b.second[i]]);
    const bool grip = gripped && (x < lower || x > upper);
    d.MakeBeam(i, micro.youngModulus, micro.poissonRatio, micro.radiusRatio,
               grip ? 0. : micro.failureStress, micro.bendingSection);
  }
  return d;
}

std::function<double()> SampleTests::Supports(DEM::StaticSolver& solver,
                                              const DEM::DiscreteDomain& d,
                                              double beamModulus) const {
  const DEM::ElementArrays& e = d.Elements();
  const double u = 1e-4 * specimen_.length; // a strain of 1e-4
  const Eigen::Vector3d pull(u, 0., 0.);
  const auto plateForce = [&solver, this]() { return -solver.BondForceOn(xMax_).x(); };
  switch (ends_) {
  case ElasticEnds::ClampedPlate:
    for (std::uint32_t i : xMin_)
      solver.Prescribe(i, e.initialPosition.Get(i), e.initialOrientation.Get(i));
    for (std::uint32_t i : xMax_) solver.Prescribe(i, e.initialPosition.Get(i) + pull, 1);
    return plateForce;
  case ElasticEnds::ClampedForce: {
    for (std::uint32_t i : xMin_)
      solver.Prescribe(i, e.initialPosition.Get(i), e.initialOrientation.Get(i));
    // About a strain of 1e-4 (E_M is of the order of E_mu); the test is linear.
    const double total = 1e-4 * beamModulus * specimen_.area;
    for (std::uint32_t i : xMax_)
      solver.SetForce(i, Eigen::Vector3d(total / static_cast<double>(xMax_.size()), 0., 0.));
    return [total]() { return total; };
  }
  case ElasticEnds::Frictionless: {
    for (std::uint32_t i : xMin_) solver.Prescribe(i, e.initialPosition.Get(i), 1);
    for (std::uint32_t i : xMax_) solver.Prescribe(i, e.initialPosition.Get(i) + pull, 1);
    const Eigen::Vector3d& axis = specimen_.axisOrigin;
    const auto distance = [&](std::uint32_t i) {
      return std::hypot(e.initialPosition.y[i] - axis.y(), e.initialPosition.z[i] - axis.z());
    };
    std::uint32_t centre = xMin_.front(), side = xMin_.front();
    for (std::uint32_t i : xMin_) {
      if (distance(i) < distance(centre)) centre = i;
      if (std::abs(e.initialPosition.y[i] - axis.y()) >
          std::abs(e.initialPosition.y[side] - axis.y()))
        side = i;
    }
    solver.Prescribe(centre, e.initialPosition.Get(centre)); // no rigid translation
    solver.Prescribe(side, e.initialPosition.Get(side), 1 | 4); // no rigid turn about X
    return plateForce;
  }
  }
  return plateForce;
}

ElasticResponse SampleTests::Elastic(const MicroParameters& micro) const {
  MicroParameters elastic = micro;
  elastic.failureStress = 0.;
  DEM::DiscreteDomain d = Prepared(elastic, false);
  DEM::StaticSolver solver(d);
  const std::function<double()> pull = Supports(solver, d, micro.youngModulus);
  const DEM::StaticSolver::Result r = solver.Solve({});
  if (!r.converged)
    throw Util::Error("the elastic test did not converge (residual " + std::to_string(r.residual) +
                      ")");
  const double force = pull();
  const DEM::TensionElasticity whole = DEM::TensionElasticity::Measure(
      specimen_, DEM::TensionSpecimen::Compute(d, false), force);
  const DEM::GaugeSection gauge = DEM::GaugeSection::Measure(d, specimen_);
  return {gauge.YoungModulus(force, specimen_.area), gauge.PoissonRatio(), whole.youngModulus,
          whole.poissonRatio, r.iterations};
}

StrengthResponse SampleTests::Strength(const MicroParameters& micro) const {
  DEM::DiscreteDomain d = Prepared(micro, true);
  const DEM::ElementArrays& e = d.Elements();
  DEM::StaticSolver solver(d);
  // Load factor 1: each face moved by u, a strain 2u/L0 of 1e-4 (the peak is found by the
  // linear prediction of StaticFailure whatever the unit). Eqs 3.24-3.25 impose d.X only:
  // the faces slide on frictionless plates, free to contract.
  const double u = 0.5e-4 * specimen_.length;
  auto prescribe = [&](double factor) {
    for (std::uint32_t i : xMin_)
      solver.Prescribe(i, e.initialPosition.Get(i) - Eigen::Vector3d(factor * u, 0., 0.), 1);
    for (std::uint32_t i : xMax_)
      solver.Prescribe(i, e.initialPosition.Get(i) + Eigen::Vector3d(factor * u, 0., 0.), 1);
  };
  // Reactions of the supports on the faces, minus the bond forces (eq 3.26).
  auto measure = [&]() {
    return 0.5 * (std::abs(solver.BondForceOn(xMax_).x()) + std::abs(solver.BondForceOn(xMin_).x()));
  };
  DEM::StaticFailure::Options options;
  options.maxIncrement = 100.; // a strain of 1e-2
  // Only the peak matters: stop once the load has fallen by 20% (the last solutions of a
  // cascade, on an almost separated sample, are the slowest).
  options.drop = 0.2;
  const DEM::StaticFailure::Result r = DEM::StaticFailure::Run(solver, d, prescribe, measure, options);
  if (!r.failed)
    throw Util::Error("the strength test did not break the sample (load factor " +
                      std::to_string(r.curve.empty() ? 0. : r.curve.back().factor) + ")");
  const DEM::StaticFailure::Point& peak = r.curve[r.peak];
  StrengthResponse s;
  s.failureStress = peak.measure / specimen_.area; // eqs 3.26-3.27
  s.peakStrain = 2. * peak.factor * u / specimen_.length;
  s.brokenAtPeak = peak.broken;
  s.solutions = r.curve.size();
  const double length = specimen_.length, breadth = 0.5 * specimen_.lateral.sum();
  s.crackStart = (d.Bonds().brokenPosition.x[r.order.front()] - specimen_.axisOrigin.x()) / length;
  s.crackStartDepth = std::min(s.crackStart, 1. - s.crackStart) * length / breadth;
  return s;
}

double SampleTests::VolumeFraction() const {
  double volume = 0.;
  for (double r : sample_.Elements().radius) volume += 4. / 3. * M_PI * r * r * r;
  return volume / (specimen_.area * specimen_.length); // eq 3.14: rho_mu = rho_M / f
}

} // namespace Calibrate
