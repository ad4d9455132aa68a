#pragma once

#include "LappingScene.hpp"

#include <map>
#include <string>

namespace Lapping {

// Runs a scene in `out` (thesis §4.3): writes out/scene.gdd, out/Lapping.inp (the scene's
// input, examples/lapping/Lapping.inp) and out/parameters.txt (its -D values, so that
// `granoo run out/Lapping.inp $(cat out/parameters.txt)` runs it again), then runs it with a
// progress line.
struct LappingRun {
  double seconds = 0.;                         // wall time of the simulation
  std::map<std::string, std::string> results; // the run's own (ComputeProblem), as JSON texts

  static LappingRun Execute(const LappingScene& scene, const std::string& out, int threads,
                            bool quiet);
};

} // namespace Lapping
