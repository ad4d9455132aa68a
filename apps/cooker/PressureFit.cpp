#include "PressureFit.hpp"

#include <cmath>
#include <cstdio>

PressureFit::Result PressureFit::Run(CompactionEngine& e, double scale,
                                     const CompactionParameters& par, bool verbose) {
  Result r;
  e.Settle(par.settleDrag, par.settleKineticRatio, par.checkInterval, par.maxTime);
  for (r.rounds = 1; r.rounds <= par.fitIterations; ++r.rounds) {
    r.converged = e.Minimise(par.forceTolerance, par.minimiserSteps);
    const double ratio = par.finalPressure / e.VirialPressure();
    if (verbose)
      std::fprintf(stderr,
                   "  fit %d     step %7ld  scale %.6f  P / P_final %.4f  residual %.2e  "
                   "contacts %8.0f  overlap %.2e\n",
                   r.rounds, e.Steps(), scale, 1. / ratio, e.ForceResidual(), e.Last().contacts,
                   e.MeanOverlap());
    if (std::abs(ratio - 1.) < par.pressureTolerance) break;
    r.converged = false;
    // Linear contacts: the pressure follows the mean overlap delta (in mean radii), and a
    // scale change ds / s moves every overlap by 2 ds / s before the packing rearranges.
    scale *= 1. + 0.5 * e.MeanOverlap() * (ratio - 1.);
    e.SetRadiusScale(scale);
  }
  r.scale = scale;
  return r;
}
