#include "GranOO/Util/Statistics.hpp"

#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace Util {
namespace {

struct Step {
  double da;
  double db;
  bool ok;
};

// Solves the 2x2 Gauss–Newton normal equations (JᵀJ)·δ = Jᵀr for the model a·exp(−b·x), with
// J = [∂f/∂a, ∂f/∂b] = [e, −a·x·e], e = exp(−b·x), r = y − a·e.
Step GaussNewtonStep(const std::vector<double>& x, const std::vector<double>& y, double a,
                     double b) {
  double jaa = 0.0, jab = 0.0, jbb = 0.0, ra = 0.0, rb = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = std::exp(-b * x[i]);
    const double da = e, db = -a * x[i] * e;
    const double r = y[i] - a * e;
    jaa += da * da;
    jab += da * db;
    jbb += db * db;
    ra += da * r;
    rb += db * r;
  }
  const double determinant = jaa * jbb - jab * jab;
  if (!(std::abs(determinant) > 1e-300)) return {0.0, 0.0, false};
  return {(jbb * ra - jab * rb) / determinant, (jaa * rb - jab * ra) / determinant, true};
}

} // namespace

void Statistics::CheckSample(const std::vector<double>& values, std::size_t minimum) {
  if (values.size() < minimum)
    throw Error("a sample of " + std::to_string(values.size()) + " value(s); at least " +
                std::to_string(minimum) + " needed");
}

void Statistics::CheckPairs(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw Error("x and y differ in size (" + std::to_string(x.size()) + " and " +
                std::to_string(y.size()) + ")");
  CheckSample(x, 2);
}

double Statistics::Mean(const std::vector<double>& values) {
  CheckSample(values, 1);
  double sum = 0.0;
  for (double v : values)
    sum += v;
  return sum / static_cast<double>(values.size());
}

double Statistics::StandardDeviation(const std::vector<double>& values) {
  CheckSample(values, 2);
  const double mean = Mean(values);
  double squares = 0.0;
  for (double v : values)
    squares += (v - mean) * (v - mean);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

double Statistics::Min(const std::vector<double>& values) {
  CheckSample(values, 1);
  return *std::min_element(values.begin(), values.end());
}

double Statistics::Max(const std::vector<double>& values) {
  CheckSample(values, 1);
  return *std::max_element(values.begin(), values.end());
}

double Statistics::RSquared(const std::vector<double>& y, double sumOfSquaredResiduals) {
  const double mean = Mean(y);
  double total = 0.0;
  for (double v : y)
    total += (v - mean) * (v - mean);
  if (total == 0.0) return sumOfSquaredResiduals == 0.0 ? 1.0 : 0.0;
  return 1.0 - sumOfSquaredResiduals / total;
}

Statistics::LinearFitResult Statistics::LinearFit(const std::vector<double>& x,
                                                  const std::vector<double>& y) {
  CheckPairs(x, y);
  const double meanX = Mean(x), meanY = Mean(y);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - meanX) * (x[i] - meanX);
    sxy += (x[i] - meanX) * (y[i] - meanY);
  }
  if (sxx == 0.0) throw Error("a linear fit needs at least two distinct x values");
  const double slope = sxy / sxx;
  const double intercept = meanY - slope * meanX;
  double residuals = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (intercept + slope * x[i]);
    residuals += r * r;
  }
  return {slope, intercept, RSquared(y, residuals)};
}

double Statistics::SumOfSquaredResiduals(const std::vector<double>& x, const std::vector<double>& y,
                                         double a, double b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - a * std::exp(-b * x[i]);
    sum += r * r;
  }
  return sum;
}

Statistics::ExponentialFitResult Statistics::ExponentialFit(const std::vector<double>& x,
                                                            const std::vector<double>& y) {
  CheckPairs(x, y);
  std::vector<double> positiveX, logY;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!(y[i] >= 0.0))
      throw Error("exponential fit: y[" + std::to_string(i) +
                      "] = " + StringConversion::ToText(y[i]) + " is negative",
                  {}, "fit counts or other non-negative values");
    if (y[i] > 0.0) positiveX.push_back(x[i]), logY.push_back(std::log(y[i]));
  }
  if (positiveX.size() < 2)
    throw Error("exponential fit: fewer than two positive values", {},
                "the log-linear start needs two points with y > 0");
  // Start: ln y = ln a − b·x over the positive values.
  const LinearFitResult start = LinearFit(positiveX, logY);
  double a = std::exp(start.intercept), b = -start.slope;
  double sse = SumOfSquaredResiduals(x, y, a, b);
  const double xSpan = Max(x) - Min(x);
  int iterations = 0;
  constexpr int maxIterations = 50;
  constexpr double tolerance = 1e-13;
  while (iterations < maxIterations) {
    const Step step = GaussNewtonStep(x, y, a, b);
    if (!step.ok) break;
    ++iterations;
    // Step halving: accept the first fraction of the step that does not raise the residual.
    double fraction = 1.0, trialSse = 0.0;
    for (int halving = 0; halving < 30; ++halving, fraction *= 0.5) {
      trialSse = SumOfSquaredResiduals(x, y, a + fraction * step.da, b + fraction * step.db);
      if (trialSse <= sse) break;
    }
    if (trialSse > sse) break; // no descent possible: at the minimum to rounding
    a += fraction * step.da;
    b += fraction * step.db;
    sse = trialSse;
    const bool smallA = std::abs(fraction * step.da) <= tolerance * std::abs(a);
    const bool smallB = std::abs(fraction * step.db) <= tolerance * (std::abs(b) + 1.0 / xSpan);
    if (smallA && smallB) break;
  }
  return {a, b, RSquared(y, sse), iterations};
}

} // namespace Util
