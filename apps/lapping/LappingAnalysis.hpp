#pragma once

#include <string>
#include <vector>

namespace Lapping {

// The post-processing of one run (thesis §4.4.1-4.4.2; docs/decisions.md "Lapping
// post-processing"), from the run's files: Sensors.txt (top wall, broken bonds), Damage.txt
// (the damage measured during the run) and FinalDamage.txt (at the end).
struct LappingAnalysis {
  // A wall-force peak: an interval where the force on the top wall exceeds PeakFactor x the
  // preload (the thesis's peaks are ~1000 x, the quiet level ~1 x).
  static constexpr double PeakFactor = 10.;
  // c90 is stabilised over the last StableFraction of the run: its mean there, and "stable"
  // when its linear trend there changes it by less than 10 %.
  static constexpr double StableFraction = 0.3;

  struct Peak {
    double start = 0., end = 0., force = 0.; // s, s, N (largest)
    bool damaging = false;                   // a bond broke during it
  };

  // Inputs the files do not hold.
  struct Context {
    double toolSpeed = 0., elementRadius = 0., preloadForce = 0.; // m/s, m (mean), N
  };

  // The subsurface damage at the end (FinalDamage.txt) and over time (Damage.txt).
  double cracks = 0., amplitude = 0., decay = 0., rSquared = 0., decayLikelihood = 0.;
  double c90Final = 0., c90Likelihood = 0., c90Empirical = 0.;
  double c90 = 0., c90Spread = 0., c90Trend = 0.; // stabilised, its spread and relative trend
  bool c90Stable = false;
  double rms = 0., pv = 0., rmsInitial = 0., pvInitial = 0.;
  double rmsLines = 0., pvLines = 0.; // the final surface read by the thesis's bare lines
  // The top wall (Fig 4.19-4.20).
  double topWallDrop = 0.;        // m, its final descent
  double stageStart = 0., stageEnd = 0.; // s: the drop reaches 10 % and 90 % of its final value
  double peakForce = 0.;          // N
  std::vector<Peak> peaks;
  double quietDuration = 0., quietDurationSpread = 0.; // s, of the peaks that break nothing
  double quietTravelOverRadius = 0.; // mean quiet duration x tool speed / element radius

  // Util::Error naming the file when one is missing or malformed.
  static LappingAnalysis Of(const std::string& dir, const Context& context);
  long QuietPeaks() const;
};

} // namespace Lapping
