#pragma once

#include "Container.hpp"
#include "Packing.hpp"

#include "GranOO/DEM/DiscreteDomain.hpp"

// Turns a compacted packing (reduced units) into a bonded sample in SI units:
// * positions and radii times `lengthUnit`, the target centred on the origin (axis x);
// * a plain bond (DiscreteDomain::AddBond) at every contact, a contact being a pair whose gap
//   |c2 - c1| - r1 - r2 is below contactTolerance x the mean radius (overlaps included);
// * the face sets xMin, xMax (ends) and radius (cylinder surface), or xMin ... zMax (box):
//   an element belongs to a face when its distance to the face, d (centre to the target's
//   face), satisfies d - radiusWeight x r < faceBand x mean radius. Samples bounded by walls
//   use radiusWeight 1, faceBand 1/2 (the gap between the sphere and the wall below half a
//   mean radius: the layer touching the wall); cut samples radiusWeight 0, faceBand 3/2 (the
//   centres within 1.5 mean radii of the cut face: the outer layer, whose mean centre lies one
//   mean radius inside, as eqs 3.8-3.9 assume). An element without a bond (a rattler, ~0.1% of
//   a packing) belongs to no face: a load or a boundary condition on it would act on a loose
//   grain (a pulled rattler flies off), not on the material. It stays in the sample (its mass
//   and volume are part of the packing's).
// A box periodic along some axes gives a periodic domain (DiscreteDomain::SetPeriodicity): the
// elements wrapped into the box, the pairs that touch across its periodic faces bonded, and
// no face sets across those axes.
struct SampleBuilder {
  struct FaceRule {
    double radiusWeight = 1., band = 0.5;
  };
  static DEM::DiscreteDomain Build(const Packing& packing, const Container& walls,
                                   double lengthUnit, double density, double contactTolerance,
                                   const FaceRule& faces);
};
