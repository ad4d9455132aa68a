#pragma once

#include "CompactionEngine.hpp"
#include "CompactionParameters.hpp"
#include "FitResult.hpp"

// The growth method's last phase, isotropic by construction: every wall stays fixed; damped
// dynamics calm the packing, then FIRE brings it to a mechanical equilibrium and, while the
// contacts' virial pressure is off finalPressure by more than pressureTolerance, the common
// radius scale is corrected and the packing minimised again. (TargetFit instead frees the end
// wall x = xHi, so the last rearrangement happens under a uniaxial load: an elastic anisotropy
// of a few % along x once the contacts are bonded, examples/isotropy.)
struct PressureFit {
  using Result = FitResult;
  static Result Run(CompactionEngine& engine, double scale, const CompactionParameters& parameters,
                    bool verbose);
};
