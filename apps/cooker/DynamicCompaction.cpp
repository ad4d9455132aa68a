#include "DynamicCompaction.hpp"

#include "CompactionEngine.hpp"
#include "GridPlacement.hpp"
#include "TargetFit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

void Report(bool verbose, const char* phase, const CompactionEngine& e, const Container& c,
            double ratio) {
  if (!verbose) return;
  std::fprintf(stderr,
               "  %-9s step %7ld  t %8.1f  wall %9.3f  scale %.5f  Ek/Ep %9.3g  contacts %8.0f  "
               "overlap %.2e  P %.3e\n",
               phase, e.Steps(), e.Time(), c.xHi, e.RadiusScale(), ratio, e.Last().contacts,
               e.MeanOverlap(), e.WallPressure());
}

} // namespace

CompactionOutcome DynamicCompaction::Run(const Container& target, const std::vector<double>& radii,
                                         const CompactionParameters& par, Random& random,
                                         bool verbose) {
  CompactionOutcome out;
  Packing& p = out.packing;
  Container c = target;
  const double rMax = *std::max_element(radii.begin(), radii.end());
  const double spacing = 2. * rMax * (1. + par.gridGap);
  c.xHi = GridPlacement::Column(p, c, radii, spacing, par.initialSpeed, random);
  c.xHi = std::max(c.xHi, target.xHi);
  c.pressureWallFree = true;
  c.pressure = par.compactionPressure;
  c.wallMass = par.wallMassLayers * c.EndArea() * 2. * 0.6 * 3. / (4. * M_PI);
  c.wallVelocity = 0.;

  CompactionEngine e(p, c, par.contact);
  const double dt = e.TimeStep();
  const double xTarget = target.xHi, length = target.xHi - target.xLo;
  const long check = std::max(1L, static_cast<long>(par.checkInterval / dt));
  const long maxSteps = static_cast<long>(par.maxTime / dt);
  double scale = 1.;
  auto servo = [&]() {
    const double rate = std::clamp(-(c.xHi - xTarget) / (length * par.servoTime),
                                   -par.servoRateMax, par.servoRateMax);
    scale *= 1. + rate * dt;
    e.SetRadiusScale(scale);
  };
  auto phase = [&](const char* name, long firstStep, double firstTime) {
    out.phases.push_back({name, e.Steps() - firstStep, e.Time() - firstTime});
  };

  // 2. compression
  e.SetDrag(par.compactionDrag);
  long first = e.Steps();
  double t0 = e.Time();
  while (e.Steps() < maxSteps) {
    e.Step();
    if (e.Steps() % check == 0) {
      Report(verbose, "compress", e, c, e.KineticRatio());
      if (e.KineticRatio() < par.compressKineticRatio) break;
    }
  }
  phase("compress", first, t0);

  // 3. shear, while the pressure ramps down (geometrically) to its final value
  first = e.Steps(), t0 = e.Time();
  const double omega = 2. * M_PI / par.shearPeriod;
  const long shearSteps = static_cast<long>(par.shearCycles * par.shearPeriod / dt);
  c.shearFriction = true;
  for (long s = 0; s < shearSteps; ++s) {
    const double t = (s + 1) * dt, w = static_cast<double>(s + 1) / static_cast<double>(shearSteps);
    c.shearOffset = par.shearAmplitude * std::sin(omega * t);
    c.shearVelocity = par.shearAmplitude * omega * std::cos(omega * t);
    c.pressure = par.compactionPressure * std::pow(par.finalPressure / par.compactionPressure, w);
    servo();
    e.Step();
    if (e.Steps() % check == 0) {
      Report(verbose, "shear", e, c, e.KineticRatio());
    }
  }
  c.shearFriction = false;
  c.shearOffset = c.shearVelocity = 0.;
  c.pressure = par.finalPressure;
  phase("shear", first, t0);

  // 4. fit
  first = e.Steps(), t0 = e.Time();
  const TargetFit::Result fit = TargetFit::Run(e, p, c, target, scale, par, verbose);
  scale = fit.scale;
  phase("fit", first, t0);

  out.RecordEnd(e, target, scale, fit.converged);
  return out;
}
