#pragma once

#include "CompactionEngine.hpp"
#include "CompactionParameters.hpp"
#include "FitResult.hpp"
#include "Container.hpp"

// The last phase of both compactions: the pressure wall, free under finalPressure, and FIRE
// minimisation bring the packing to a mechanical equilibrium ("stable": rms net force below
// forceTolerance x the mean contact force, the wall's net force below forceTolerance x its
// load); while the pressure wall is off the target by more than positionTolerance x L, the
// packing is stretched along x onto the target, the radii are scaled by the cube root of the
// stretch (the elements' volume follows the packing's) and it is minimised again. The sample
// then fills the target shape.
struct TargetFit {
  using Result = FitResult;
  // `container` is the engine's; `target` holds the target walls.
  static Result Run(CompactionEngine& engine, Packing& packing, Container& container,
                    const Container& target, double scale, const CompactionParameters& parameters,
                    bool verbose);
};
