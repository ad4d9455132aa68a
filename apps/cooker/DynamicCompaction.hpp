#pragma once

#include "CompactionOutcome.hpp"
#include "CompactionParameters.hpp"
#include "Random.hpp"

#include <vector>

// The thesis's dynamic compaction (thesis §3.3.1), the cooker's default method:
//
// 1. the elements (radii given, mean 1) sit on a simple cubic grid of spacing
//    2 rMax (1 + gridGap) filling the target cross-section, stacked from the shear wall
//    (x = target.xLo) as a column longer than the target; random initial velocities;
// 2. compression: the pressure wall (free plane, mass of wallMassLayers layers of elements)
//    is pushed by compactionPressure onto the column until the motion has calmed down
//    (kinetic / potential energy < compressKineticRatio);
// 3. shear: the shear wall moves along y as A sin(2 pi t / T) for shearCycles periods and drags
//    the elements that touch it by friction (mu), while the pressure ramps down geometrically
//    to finalPressure. Meanwhile a slow servo on the common radius scale brings the pressure
//    wall towards the target length (the lateral walls are the target's from the start);
// 4. fit: FIRE minimisation to a mechanical equilibrium at finalPressure ("stable": rms net
//    force below forceTolerance x the mean contact force); while the pressure wall is off the
//    target by more than positionTolerance, the packing is stretched along x onto the target,
//    the radii scaled by the cube root of the stretch, and minimised again.
// The walls are then dropped: the outcome keeps the elements and the target walls.
struct DynamicCompaction {
  static CompactionOutcome Run(const Container& target, const std::vector<double>& radii,
                               const CompactionParameters& parameters, Random& random,
                               bool verbose);
};
