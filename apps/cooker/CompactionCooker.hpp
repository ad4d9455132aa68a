#pragma once

#include "CompactionOutcome.hpp"
#include "CookOptions.hpp"

#include "GranOO/DEM/DiscreteDomain.hpp"

// Cooks a compacted, bonded sample (thesis §3.3): checks the request, chooses the length unit
// (the mean radius at which `count` elements would fill the target at the expected volume
// fraction), runs the chosen compaction in reduced units, cuts the target out of it (default
// surface; SampleCutter) and builds the bonded sample (SampleBuilder).
struct CompactionCooker {
  struct Result {
    DEM::DiscreteDomain domain;
    CompactionOutcome outcome; // its packing is left empty
    double lengthUnit = 0.;    // [m] per reduced length
    double expectedFraction = 0.;
    double seconds = 0.;       // compaction and bonding wall time
    double cutScale = 1.;      // the cut's similarity factor (cut samples)
    std::size_t dropped = 0;   // elements compacted but cut away
  };

  // Throws Util::Error (with a hint) on a bad request: non-positive or non-finite sizes,
  // count < 2 or too small for the shape, dispersion outside [0, 1], bad density.
  static void Check(const CookOptions& options);
  static Result Cook(const CookOptions& options);
  // Util::Error naming what would be needed and what is there unless the memory available
  // can cook `count` elements: about 8.2 kB per element were measured at the peak of a cook
  // (3,000 and 12,000 elements, docs/performance.md), 8.5 kB kept. `count` is the text asked.
  static void RequireMemory(double count, const std::string& countText);

  // The global volume fraction expected over the equivalent shape: the bulk random close
  // packing fraction less a wall layer of depleted density (calibrated on cooked samples).
  static double ExpectedFraction(const CookOptions& options);
  // The mean radius [m] at which count elements fill the target at ExpectedFraction().
  static double MeanRadius(const CookOptions& options);
};
