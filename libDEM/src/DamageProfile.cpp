#include "GranOO/DEM/DamageProfile.hpp"

#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/Statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace DEM {

namespace {

const double NaN = std::numeric_limits<double>::quiet_NaN();

// Eq 4.22: the depth above which a tenth of an exponential law's samples lie.
double C90(double b) { return b > 0. ? std::log(10.) / b : NaN; }

// The 90th percentile, linear between order statistics.
double Percentile90(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const double rank = 0.9 * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (rank - static_cast<double>(below)) * (values[above] - values[below]);
}

} // namespace

DamageProfile DamageProfile::Of(const std::vector<double>& depths, double binWidth) {
  if (!(binWidth > 0.) || !std::isfinite(binWidth))
    throw Util::Error("damage profile: the bin width must be positive and finite");
  DamageProfile p;
  p.binWidth = binWidth;
  p.samples = depths.size();
  p.a = p.b = p.rSquared = p.bLikelihood = p.c90 = p.c90Likelihood = p.c90Empirical = NaN;
  p.meanDepth = p.maxDepth = NaN;
  if (depths.empty()) return p;
  double sum = 0., deepest = 0.;
  for (const double d : depths) {
    if (!(d >= 0.) || !std::isfinite(d))
      throw Util::Error("damage profile: a depth is negative or not finite");
    sum += d, deepest = std::max(deepest, d);
    const std::size_t bin = static_cast<std::size_t>(d / binWidth);
    if (bin >= p.counts.size()) p.counts.resize(bin + 1, 0.);
    p.counts[bin] += 1.;
  }
  p.meanDepth = sum / static_cast<double>(depths.size());
  p.maxDepth = deepest;
  if (p.meanDepth > 0.) p.bLikelihood = 1. / p.meanDepth;
  p.c90Likelihood = C90(p.bLikelihood);
  p.c90Empirical = Percentile90(depths);
  std::vector<double> x;
  for (std::size_t k = 0; k < p.counts.size(); ++k)
    x.push_back((static_cast<double>(k) + 0.5) * binWidth);
  const auto filled = std::count_if(p.counts.begin(), p.counts.end(), [](double c) { return c > 0.; });
  if (filled >= 2 && depths.size() >= MinimumFitSamples) {
    const std::vector<double>& y = p.counts;
    const Util::Statistics::ExponentialFitResult fit = Util::Statistics::ExponentialFit(x, y);
    p.a = fit.a, p.b = fit.b, p.rSquared = fit.rSquared;
    p.c90 = C90(p.b);
  }
  return p;
}

} // namespace DEM
