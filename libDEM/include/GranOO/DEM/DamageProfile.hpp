#pragma once

#include <cstddef>
#include <vector>

namespace DEM {

// The depth profile of the micro-cracks (thesis §4.4.1, eqs 4.20-4.22): their histogram in
// bins of `binWidth` from depth 0, the exponential a exp(-b x) fitted to it by nonlinear least
// squares (at the bins' centres, up to the deepest crack's bin, empty bins as zeros; thesis
// eq 4.20, whose fit method is not given), the maximum-likelihood decay of an
// exponential law, b = 1 / mean depth, and the depth c90 above which a tenth of the cracks
// lie: ln(10) / b of each fit (eq 4.22) and the sample's own 90th percentile.
// docs/decisions.md, "Subsurface damage". Depths and widths in any one unit (b in its inverse).
struct DamageProfile {
  // Fewer cracks than this give no least-squares fit (a, b, c90 NaN): a histogram of a handful
  // of cracks has no shape to fit.
  static constexpr std::size_t MinimumFitSamples = 10;

  double binWidth = 0.;
  std::vector<double> counts; // bin k: depths in [k w, (k + 1) w)
  std::size_t samples = 0;
  double a, b, rSquared; // the least-squares fit; NaN with fewer than 2 filled bins or samples
  double bLikelihood;              // NaN without a positive mean depth
  double c90, c90Likelihood, c90Empirical;
  double meanDepth, maxDepth;

  // Util::Error for a non-positive bin width or a negative or non-finite depth.
  static DamageProfile Of(const std::vector<double>& depths, double binWidth);
};

} // namespace DEM
