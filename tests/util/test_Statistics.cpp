#include "GranOO/Util/Statistics.hpp"

#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

using Util::Statistics;

namespace {

// Samples of y = a·exp(−b·x) at n points evenly spread over [0, xMax].
void Exponential(double a, double b, int n, double xMax, std::vector<double>& x,
                 std::vector<double>& y) {
  x.clear();
  y.clear();
  for (int i = 0; i < n; ++i) {
    x.push_back(xMax * i / (n - 1));
    y.push_back(a * std::exp(-b * x.back()));
  }
}

// The unweighted residual of y = a exp(-b x).
double SumOfSquares(const std::vector<double>& x, const std::vector<double>& y, double a,
                    double b) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += std::pow(y[i] - a * std::exp(-b * x[i]), 2);
  return s;
}

// (a, b) minimises that residual among its neighbours.
void ExpectLocalMinimum(const std::vector<double>& x, const std::vector<double>& y, double a,
                        double b) {
  const double best = SumOfSquares(x, y, a, b);
  for (double da : {-1e-3, 1e-3})
    for (double db : {-1e-5, 1e-5}) EXPECT_LE(best, SumOfSquares(x, y, a + da, b + db));
}

} // namespace

TEST(Statistics, MeanStandardDeviationMinMaxHandComputed) {
  // {2, 4, 4, 4, 5, 5, 7, 9}: sum 40, mean 5; squared deviations sum 32;
  // sample variance 32/7, so s = sqrt(32/7) = 2.138089935...
  const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(Statistics::Mean(v), 5.0);
  EXPECT_NEAR(Statistics::StandardDeviation(v), std::sqrt(32.0 / 7.0), 1e-15);
  EXPECT_DOUBLE_EQ(Statistics::Min(v), 2.0);
  EXPECT_DOUBLE_EQ(Statistics::Max(v), 9.0);
  // {1, 2}: mean 1.5, s = sqrt(0.5) (n − 1 = 1).
  EXPECT_NEAR(Statistics::StandardDeviation({1.0, 2.0}), std::sqrt(0.5), 1e-15);
  EXPECT_DOUBLE_EQ(Statistics::Min({-3.0}), -3.0);
}

TEST(Statistics, DegenerateSamplesAreErrors) {
  EXPECT_THROW(Statistics::Mean({}), Util::Error);
  EXPECT_THROW(Statistics::Min({}), Util::Error);
  EXPECT_THROW(Statistics::Max({}), Util::Error);
  EXPECT_THROW(Statistics::StandardDeviation({1.0}), Util::Error);
  EXPECT_THROW(Statistics::LinearFit({1.0, 2.0}, {1.0}), Util::Error);
  EXPECT_THROW(Statistics::LinearFit({1.0, 1.0}, {1.0, 2.0}), Util::Error); // same x
}

TEST(Statistics, LinearFitRecoversAnExactLine) {
  // y = 3 − 0.5 x at x = 0..9: an exact fit, r² = 1.
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i) {
    x.push_back(i);
    y.push_back(3.0 - 0.5 * i);
  }
  const auto fit = Statistics::LinearFit(x, y);
  EXPECT_NEAR(fit.slope, -0.5, 1e-14);
  EXPECT_NEAR(fit.intercept, 3.0, 1e-14);
  EXPECT_NEAR(fit.rSquared, 1.0, 1e-14);
}

TEST(Statistics, LinearFitHandComputedScatter) {
  // Points (0,0) (1,1) (2,1) (3,2): mean x 1.5, mean y 1, Sxx = 5, Sxy = 3 -> slope 0.6,
  // intercept 1 − 0.9 = 0.1; residuals −0.1, 0.3, −0.3, 0.1: SSres = 0.2, SStot = 2, r² = 0.9.
  const auto fit = Statistics::LinearFit({0, 1, 2, 3}, {0, 1, 1, 2});
  EXPECT_NEAR(fit.slope, 0.6, 1e-15);
  EXPECT_NEAR(fit.intercept, 0.1, 1e-15);
  EXPECT_NEAR(fit.rSquared, 0.9, 1e-14);
}

TEST(Statistics, ExponentialFitRecoversExactThesisParameters) {
  // Thesis eq 4.21: a = 55, b = 0.13 (reference lapping run). 50 exact samples on [0, 30].
  std::vector<double> x, y;
  Exponential(55.0, 0.13, 50, 30.0, x, y);
  const auto fit = Statistics::ExponentialFit(x, y);
  EXPECT_NEAR(fit.a, 55.0, 55.0 * 1e-9);
  EXPECT_NEAR(fit.b, 0.13, 0.13 * 1e-9);
  EXPECT_NEAR(fit.rSquared, 1.0, 1e-12);
}

TEST(Statistics, ExponentialFitWithinFivePercentUnderTenPercentNoise) {
  // Each sample multiplied by (1 + ε), ε uniform in [−0.1, 0.1] drawn from raw std::mt19937
  // output (seed 2012) so the data are identical on every standard library.
  std::vector<double> x, y;
  Exponential(55.0, 0.13, 50, 30.0, x, y);
  std::mt19937 generator(2012);
  for (double& v : y) {
    const double u = static_cast<double>(generator()) / 4294967296.0; // [0, 1)
    v *= 1.0 + 0.1 * (2.0 * u - 1.0);
  }
  const auto fit = Statistics::ExponentialFit(x, y);
  EXPECT_NEAR(fit.a, 55.0, 0.05 * 55.0);
  EXPECT_NEAR(fit.b, 0.13, 0.05 * 0.13);
  EXPECT_GT(fit.rSquared, 0.95);
  EXPECT_GE(fit.iterations, 1);
}

TEST(Statistics, ExponentialFitMinimisesTheUnweightedResidual) {
  // The Gauss–Newton result must beat the log-linear start it came from (and nearby points).
  std::vector<double> x, y;
  Exponential(55.0, 0.13, 20, 30.0, x, y);
  y[0] *= 1.2; // a strong outlier near the surface
  y[10] *= 0.7;
  const auto fit = Statistics::ExponentialFit(x, y);
  const double best = SumOfSquares(x, y, fit.a, fit.b);
  ExpectLocalMinimum(x, y, fit.a, fit.b);
  std::vector<double> logY;
  for (double v : y)
    logY.push_back(std::log(v));
  const auto start = Statistics::LinearFit(x, logY);
  EXPECT_LT(best, SumOfSquares(x, y, std::exp(start.intercept), -start.slope));
}

TEST(Statistics, ExponentialFitCountsEmptyBinsAsZeros) {
  // A histogram's empty bins are data (y = 0): the fit minimises the residual over them too,
  // so it decays faster than the fit of the non-empty bins alone.
  std::vector<double> x, y;
  Exponential(55.0, 0.13, 20, 30.0, x, y);
  for (std::size_t i = 12; i < y.size(); i += 2) y[i] = 0.0;
  const auto fit = Statistics::ExponentialFit(x, y);
  ExpectLocalMinimum(x, y, fit.a, fit.b);
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (y[i] > 0.0) xs.push_back(x[i]), ys.push_back(y[i]);
  EXPECT_GT(fit.b, Statistics::ExponentialFit(xs, ys).b);
}

TEST(Statistics, ExponentialFitNeedsNonNegativeYAndTwoPositive) {
  EXPECT_THROW(Statistics::ExponentialFit({0, 1, 2}, {3.0, -1.0, 1.0}), Util::Error);
  EXPECT_THROW(Statistics::ExponentialFit({0, 1, 2}, {3.0, 0.0, 0.0}), Util::Error);
}
