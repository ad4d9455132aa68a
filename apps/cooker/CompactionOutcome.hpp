#pragma once

#include "Container.hpp"
#include "Packing.hpp"

#include <string>
#include <vector>

class CompactionEngine;

// What a compaction protocol hands back: the final spheres (reduced units, radii at their
// final scale), the walls they fill, and how it went.
struct CompactionOutcome {
  struct Phase {
    std::string name;
    long steps = 0;
    double time = 0.;
  };
  Packing packing;
  Container container; // the target walls
  std::vector<Phase> phases;
  long steps = 0;
  double timeStep = 0.;
  double radiusScale = 1.;
  double kineticRatio = 0.;   // final kinetic / potential energy
  double meanOverlap = 0.;    // final mean overlap of the touching pairs [r]
  double wallPressure = 0.;   // final mean wall stress [k / r]
  bool stable = false;
  long neighbourBuilds = 0;
  double detectionSeconds = 0., forceSeconds = 0.;

  // Fills everything but the packing and the phases from the engine's final state.
  void RecordEnd(const CompactionEngine& engine, const Container& target, double scale, bool converged);
};
