#include "GrowthCompaction.hpp"

#include "CompactionEngine.hpp"
#include "GridPlacement.hpp"
#include "PressureFit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

CompactionOutcome GrowthCompaction::Run(const Container& target, const std::vector<double>& radii,
                                        const CompactionParameters& par, Random& random,
                                        bool verbose) {
  CompactionOutcome out;
  Packing& p = out.packing;
  Container c = target;
  c.pressureWallFree = false;
  const double spacing = GridPlacement::Fill(p, c, radii, par.initialSpeed, random);
  const double rMax = *std::max_element(radii.begin(), radii.end());
  double scale = std::min(1., 0.5 * spacing / rMax);

  CompactionEngine e(p, c, par.contact);
  e.SetRadiusScale(scale);
  const double dt = e.TimeStep();
  const long check = std::max(1L, static_cast<long>(par.checkInterval / dt));
  const long maxSteps = static_cast<long>(par.maxTime / dt);
  auto report = [&](const char* phase) {
    if (!verbose) return;
    std::fprintf(stderr,
                 "  %-9s step %7ld  t %8.1f  scale %.5f  Ek/Ep %9.3g  contacts %8.0f  overlap "
                 "%.2e  P %.3e\n",
                 phase, e.Steps(), e.Time(), scale, e.KineticRatio(), e.Last().contacts,
                 e.MeanOverlap(), e.VirialPressure());
  };

  // Early stop (thesis §3.6.6, badly compacted samples): the inflation ends, unstabilised, as soon
  // as the contact coordination 2 contacts / N reaches par.stopCoordination.
  const double elements = static_cast<double>(p.Size());
  auto reached = [&]() {
    return par.stopCoordination > 0. && 2. * e.Last().contacts / elements >= par.stopCoordination;
  };

  // 2. inflation
  e.SetDrag(par.compactionDrag);
  long first = e.Steps();
  double t0 = e.Time();
  while (e.Steps() < maxSteps) {
    scale *= 1. + par.growthRate * dt;
    e.SetRadiusScale(scale);
    e.Step();
    if (reached()) {
      out.phases.push_back({"inflate", e.Steps() - first, e.Time() - t0});
      report("stopped");
      out.RecordEnd(e, target, scale, false);
      return out;
    }
    if (e.VirialPressure() >= par.growthPressure * par.finalPressure) break;
    if (e.Steps() % check == 0) {
      report("inflate");
    }
  }
  out.phases.push_back({"inflate", e.Steps() - first, e.Time() - t0});

  // 3. fit: every wall fixed, the radii scaled to the final pressure
  first = e.Steps(), t0 = e.Time();
  const PressureFit::Result fit = PressureFit::Run(e, scale, par, verbose);
  scale = fit.scale;
  out.phases.push_back({"fit", e.Steps() - first, e.Time() - t0});

  out.RecordEnd(e, target, scale, fit.converged);
  return out;
}
