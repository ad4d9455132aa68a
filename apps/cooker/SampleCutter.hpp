#pragma once

#include "Container.hpp"
#include "Packing.hpp"

#include <cstddef>

// Cuts the target shape out of a packing compacted in a container larger by a margin on every
// face (the cooker's default surface, `--surface cut`): flat walls order the layer of elements
// that touches them (their contacts lie in the wall's plane, which a cube's three wall
// orientations turn into a strong anisotropy), and the cut drops that layer.
//
// The depth of an element is the distance from its centre to the target's surface (positive
// inside). The packing is scaled about the target's centre by the factor q (a similarity: its
// structure is unchanged) for which exactly `count` elements lie deeper than depth x their mean
// radius, and those are kept (in their order). With depth = 1/2, the spheres of the outer
// layer stick out of the target as much as the voids between them reach in: the kept sample
// fills the target shape (its equivalent shape, eqs 3.8-3.9, matches it).
struct SampleCutter {
  struct Result {
    double scale = 1.;       // q
    std::size_t dropped = 0; // elements removed
  };
  static Result Run(Packing& packing, const Container& target, std::size_t count, double depth);
  // Signed distance from a point to the target's surface, positive inside.
  static double Depth(const Container& target, double x, double y, double z);
};
