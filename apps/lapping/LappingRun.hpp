#pragma once

#include "LappingScene.hpp"

#include <cstdint>
#include <map>
#include <string>

namespace Lapping {

// Runs a scene in `out` (thesis §4.3): writes out/scene.gdd, out/Lapping.inp (the scene's
// input, examples/lapping/Lapping.inp) and out/parameters.txt (its -D values, so that
// `granoo run out/Lapping.inp $(cat out/parameters.txt)` runs it again), then runs it with a
// progress line.
// With checkpoints every > 0 it writes out/checkpoint.gdd every so many steps and on SIGINT or
// SIGTERM (docs/checkpoint.md); restart continues the run from it.
struct RunCheckpoints {
  std::int64_t every = 0;
  bool restart = false;
};

struct LappingRun {
  double seconds = 0.;                         // wall time of the simulation (this invocation's)
  std::map<std::string, std::string> results; // the run's own (ComputeProblem), as JSON texts
  int interruptedBy = 0;                       // the signal that stopped it, or 0

  static LappingRun Execute(const LappingScene& scene, const std::string& out, int threads,
                            bool quiet, const RunCheckpoints& checkpoints = {});
};

} // namespace Lapping
