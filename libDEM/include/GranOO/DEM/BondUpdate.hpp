#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

namespace DEM {

// Computes the reaction of every intact bond from the current placement of its two elements
// (each law's pass, BondLaw::Compute), breaks the bonds whose stress ratio reaches 1 (beams:
// thesis eqs 3.21-3.23), and adds the reactions to the elements' force and torque
// accumulators.
//
// Two passes, both parallel and deterministic for a fixed thread count: one over bonds writes
// each bond's response into its own slots; one over elements gathers the responses of its
// incident bonds (no atomics, no races).
struct BondUpdate {
  struct Options {
    bool computeEnergy = false; // fill domain.energy strain terms (thesis Appendix D)
    bool allowFailure = true;   // break beams that reach their failure stress
  };
  static void Apply(DiscreteDomain& domain, const Options& options);
};

} // namespace DEM
