#include "TargetFit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

TargetFit::Result TargetFit::Run(CompactionEngine& e, Packing& p, Container& c,
                                 const Container& target, double scale,
                                 const CompactionParameters& par, bool verbose) {
  Result r;
  c.pressureWallFree = true;
  c.pressure = par.finalPressure;
  const double length = target.xHi - target.xLo;
  e.Settle(par.settleDrag, par.settleKineticRatio, par.checkInterval, par.maxTime);
  if (verbose)
    std::fprintf(stderr, "  settle    step %7ld  wall %9.3f  Ek/Ep %.3g\n", e.Steps(), c.xHi,
                 e.KineticRatio());
  for (r.rounds = 1; r.rounds <= par.fitIterations; ++r.rounds) {
    r.converged = e.Minimise(par.forceTolerance, par.minimiserSteps);
    const double stretch = length / (c.xHi - target.xLo);
    if (verbose)
      std::fprintf(stderr,
                   "  fit %d     step %7ld  wall %9.3f  stretch %.5f  scale %.5f  residual %.2e  "
                   "contacts %8.0f  overlap %.2e  P %.3e\n",
                   r.rounds, e.Steps(), c.xHi, stretch, scale, e.ForceResidual(), e.Last().contacts,
                   e.MeanOverlap(), e.WallPressure());
    if (std::abs(stretch - 1.) < par.positionTolerance) break;
    r.converged = false;
    for (std::size_t i = 0; i < p.Size(); ++i) p.x[i] = target.xLo + (p.x[i] - target.xLo) * stretch;
    c.xHi = target.xHi;
    scale *= std::cbrt(stretch);
    e.SetRadiusScale(scale);
  }
  r.scale = scale;
  return r;
}
