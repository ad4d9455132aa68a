#include "GranOO/DEM/StaticFailure.hpp"

#include "GranOO/Util/Error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace DEM {

namespace {

bool IsLive(const BondArrays& b, std::size_t i) {
  return b.law[i] != BondLawTable::Plain && !b.broken[i];
}

// Breaks every intact beam at or past its threshold, appending it to `order`; returns how many.
std::size_t BreakOverstressed(DiscreteDomain& domain, std::vector<std::uint32_t>& order) {
  BondArrays& b = domain.Bonds();
  const std::size_t before = order.size();
  for (std::uint32_t i = 0; i < b.Size(); ++i)
    if (IsLive(b, i) && b.stressRatio[i] >= 1.) domain.Break(i), order.push_back(i);
  return order.size() - before;
}

double LargestStressRatio(const BondArrays& b) {
  double worst = 0.;
  for (std::size_t i = 0; i < b.Size(); ++i)
    if (IsLive(b, i)) worst = std::max(worst, b.stressRatio[i]);
  return worst;
}

void SolveOrThrow(StaticSolver& solver, const StaticSolver::Options& options, double factor) {
  const StaticSolver::Result r = solver.Solve(options);
  if (!r.converged)
    throw Util::Error("StaticFailure: no static equilibrium at load factor " +
                          std::to_string(factor) + " (residual " + std::to_string(r.residual) +
                          " after " + std::to_string(r.iterations) + " iterations)",
                      {}, "raise MaxIterations or Tolerance of SolveStatic");
}

// Predictor for a new load factor: the response before a break being linear, the displacement
// and rotation of every element scale with the factor (x = x0 + s (x - x0), q = exp(s log(q
// q0^-1)) q0), which leaves Newton only the non-linear and post-break corrections.
void ScaleDisplacements(DiscreteDomain& domain, double s) {
  ElementArrays& e = domain.Elements();
  for (std::size_t i = 0; i < e.Size(); ++i) {
    const Eigen::Vector3d x0 = e.initialPosition.Get(i);
    e.position.Set(i, x0 + s * (e.position.Get(i) - x0));
    const Eigen::Quaterniond q0 = e.initialOrientation.Get(i);
    const Eigen::AngleAxisd turn(e.orientation.Get(i) * q0.conjugate());
    e.orientation.Set(i, (Eigen::Quaterniond(Eigen::AngleAxisd(s * turn.angle(), turn.axis())) * q0)
                             .normalized());
  }
}

} // namespace

StaticFailure::Result StaticFailure::Run(StaticSolver& solver, DiscreteDomain& domain,
                                         const std::function<void(double)>& prescribe,
                                         const std::function<double()>& measure,
                                         const Options& options) {
  Result result;
  double factor = options.initialFactor;
  double peak = 0.;
  int steps = 0;
  auto record = [&]() {
    const Point p{factor, measure(), domain.BrokenBondCount()};
    result.curve.push_back(p);
    if (std::abs(p.measure) > peak) {
      peak = std::abs(p.measure);
      result.peak = result.curve.size() - 1;
    }
    return std::abs(p.measure);
  };
  while (factor <= options.maxFactor && steps < options.maxSteps) {
    prescribe(factor);
    SolveOrThrow(solver, options.solver, factor);
    ++steps;
    record();
    // Break and re-solve at the same factor until no beam is past its threshold. A cascade
    // with no equilibrium left is an unstable crack (a piece held by free components only
    // slides away): the sample has failed at the peak reached.
    while (BreakOverstressed(domain, result.order) > 0 && steps < options.maxSteps) {
      const StaticSolver::Result r = solver.Solve(options.solver);
      ++steps;
      if (!r.converged) {
        result.failed = result.unstable = true;
        return result;
      }
      if (record() < (1. - options.drop) * peak) {
        result.failed = true;
        return result;
      }
    }
    const double ratio = LargestStressRatio(domain.Bonds());
    if (!(ratio > 0.)) break; // nothing left to load
    // Linear prediction of the next break (thesis eqs 3.21-3.23 scale with the load).
    const double next = std::min(factor + options.maxIncrement,
                                 std::max(factor / ratio * (1. + options.overshoot),
                                          factor * (1. + options.overshoot)));
    ScaleDisplacements(domain, next / factor);
    factor = next;
  }
  return result;
}

} // namespace DEM
