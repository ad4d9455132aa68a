#pragma once

#include "CompactionOutcome.hpp"
#include "CompactionParameters.hpp"
#include "Random.hpp"

#include <vector>

// The faster alternative (`--method growth`), a Lubachevsky-Stillinger-like inflation inside
// the fixed target walls (all frictionless):
//
// 1. the elements sit on the largest simple cubic grid of the target holding them (sites drawn
//    at random when there are more), radii scaled so that nothing overlaps; random velocities;
// 2. inflation: the common radius scale grows at d ln s / dt = growthRate until the contacts'
//    virial pressure reaches finalPressure;
// 3. fit (TargetFit, as the dynamic compaction's): the end wall x = xHi is freed under
//    finalPressure and FIRE brings the packing to a mechanical equilibrium, stretched back
//    onto the target length between rounds.
struct GrowthCompaction {
  static CompactionOutcome Run(const Container& target, const std::vector<double>& radii,
                               const CompactionParameters& parameters, Random& random,
                               bool verbose);
};
