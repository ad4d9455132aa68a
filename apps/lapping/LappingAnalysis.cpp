#include "LappingAnalysis.hpp"

#include "ColumnTable.hpp"

#include "GranOO/Util/Statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace Lapping {

namespace {

const double NaN = std::numeric_limits<double>::quiet_NaN();

double MeanOrNaN(const std::vector<double>& v) { return v.empty() ? NaN : Util::Statistics::Mean(v); }
double SpreadOrNaN(const std::vector<double>& v) {
  return v.size() < 2 ? NaN : Util::Statistics::StandardDeviation(v);
}

// The time at which a sampled series first reaches `level` (linear between samples).
double Crossing(const std::vector<double>& t, const std::vector<double>& y, double level) {
  for (std::size_t k = 1; k < y.size(); ++k)
    if (y[k] >= level && y[k - 1] < level)
      return t[k - 1] + (t[k] - t[k - 1]) * (level - y[k - 1]) / (y[k] - y[k - 1]);
  return y.empty() || y.front() < level ? NaN : t.front();
}

} // namespace

LappingAnalysis LappingAnalysis::Of(const std::string& dir, const Context& context) {
  LappingAnalysis r;
  const ColumnTable final = ColumnTable::Read(dir + "/FinalDamage.txt");
  const auto last = [&](const char* name) { return final.Column(name).back(); };
  r.cracks = last("Cracks[-]");
  r.amplitude = last("A[-]"), r.decay = last("B[1/m]"), r.rSquared = last("RSquared[-]");
  r.decayLikelihood = last("BLikelihood[1/m]");
  r.c90Final = last("C90[m]"), r.c90Likelihood = last("C90Likelihood[m]");
  r.c90Empirical = last("C90Empirical[m]");
  r.rms = last("Rms[m]"), r.pv = last("Pv[m]");
  const ColumnTable lines = ColumnTable::Read(dir + "/FinalLines.txt");
  r.rmsLines = lines.Column("Rms[m]").back(), r.pvLines = lines.Column("Pv[m]").back();

  const ColumnTable damage = ColumnTable::Read(dir + "/Damage.txt");
  const std::vector<double>& t = damage.Column("Time[s]");
  const std::vector<double>& c90 = damage.Column("C90[m]");
  r.rmsInitial = damage.Column("Rms[m]").front(), r.pvInitial = damage.Column("Pv[m]").front();
  const ColumnTable sensors = ColumnTable::Read(dir + "/Sensors.txt");
  const std::vector<double>& time = sensors.Column("Time[s]");
  const double end = time.back();
  std::vector<double> window, windowTime;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= (1. - StableFraction) * end && std::isfinite(c90[k]))
      window.push_back(c90[k]), windowTime.push_back(t[k]);
  r.c90 = MeanOrNaN(window), r.c90Spread = SpreadOrNaN(window);
  r.c90Trend = NaN;
  if (window.size() >= 3) {
    const double slope = Util::Statistics::LinearFit(windowTime, window).slope;
    r.c90Trend = slope * (windowTime.back() - windowTime.front()) / r.c90;
  }
  r.c90Stable = std::abs(r.c90Trend) < 0.1;

  // The top wall: its descent (Fig 4.19) and the force on it (Fig 4.20).
  std::vector<double> drop;
  for (const double y : sensors.Column("TopWall_DisplacementY[m]")) drop.push_back(-y);
  r.topWallDrop = drop.back();
  r.stageStart = Crossing(time, drop, 0.1 * r.topWallDrop);
  r.stageEnd = Crossing(time, drop, 0.9 * r.topWallDrop);
  const std::vector<double>& force = sensors.Column("TopWall_ForceY[N]");
  const std::vector<double>& broken = sensors.Column("Global_BrokenBonds[-]");
  r.peakForce = *std::max_element(force.begin(), force.end());
  const double threshold = PeakFactor * context.preloadForce;
  std::vector<double> quiet;
  for (std::size_t k = 1; k < force.size(); ++k) {
    if (!(force[k] > threshold && force[k - 1] <= threshold)) continue;
    const std::size_t first = k;
    Peak p;
    p.start = time[k - 1] + (time[k] - time[k - 1]) * (threshold - force[k - 1]) / (force[k] - force[k - 1]);
    while (k < force.size() && force[k] > threshold) p.force = std::max(p.force, force[k]), ++k;
    if (k == force.size()) break; // still loaded at the end: no duration
    p.end = time[k - 1] + (time[k] - time[k - 1]) * (force[k - 1] - threshold) / (force[k - 1] - force[k]);
    p.damaging = broken[k] > broken[first - 1];
    if (!p.damaging) quiet.push_back(p.end - p.start);
    r.peaks.push_back(p);
  }
  r.quietDuration = MeanOrNaN(quiet), r.quietDurationSpread = SpreadOrNaN(quiet);
  r.quietTravelOverRadius = r.quietDuration * context.toolSpeed / context.elementRadius;
  return r;
}

long LappingAnalysis::QuietPeaks() const {
  return std::count_if(peaks.begin(), peaks.end(), [](const Peak& p) { return !p.damaging; });
}

} // namespace Lapping
