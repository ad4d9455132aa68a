#pragma once

#include <vector>

namespace Util {

// Descriptive statistics and least-squares fits on samples. Every function throws Util::Error
// for input it cannot handle (empty sample, mismatched sizes, degenerate abscissae).
class Statistics {
public:
  struct LinearFitResult {
    double slope;
    double intercept;
    double rSquared; // coefficient of determination, 1 for an exact fit
  };

  struct ExponentialFitResult {
    double a; // value at x = 0
    double b; // decay rate: y = a·exp(−b·x)
    double rSquared;
    int iterations; // Gauss–Newton iterations performed
  };

  Statistics() = delete;

  static double Mean(const std::vector<double>& values);
  // The SAMPLE standard deviation, sqrt(Σ(v − mean)² / (n − 1)); needs n >= 2.
  static double StandardDeviation(const std::vector<double>& values);
  static double Min(const std::vector<double>& values);
  static double Max(const std::vector<double>& values);

  // Ordinary least squares y = intercept + slope·x; needs two distinct x.
  static LinearFitResult LinearFit(const std::vector<double>& x, const std::vector<double>& y);

  // Least squares y = a·exp(−b·x) (thesis eq 4.20, subsurface-damage depth profiles). Starts from
  // the straight-line fit of ln y over the y > 0, then minimises the unweighted
  // Σ(y − a·exp(−b·x))² over every point (empty histogram bins are zeros) by Gauss–Newton with
  // step halving. Every y must be >= 0, two of them > 0. b is not constrained to be >= 0.
  static ExponentialFitResult ExponentialFit(const std::vector<double>& x,
                                             const std::vector<double>& y);

private:
  static void CheckSample(const std::vector<double>& values, std::size_t minimum);
  static void CheckPairs(const std::vector<double>& x, const std::vector<double>& y);
  static double SumOfSquaredResiduals(const std::vector<double>& x, const std::vector<double>& y,
                                      double a, double b);
  static double RSquared(const std::vector<double>& y, double sumOfSquaredResiduals);
};

} // namespace Util
