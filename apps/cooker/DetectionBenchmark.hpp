#pragma once

#include <vector>

// `cooker bench-detection`: the cost of contact detection against the element count, on
// jittered face-centred cubic packings of volume fraction ~0.64 (radii of dispersion 0.25):
// the time of one neighbour-list build (cell grid, O(N)), of one step of the compaction engine
// (contact pass over the list, walls, integration) and the rebuilds those steps needed.
struct DetectionBenchmark {
  struct Row {
    long elements = 0;
    double buildSeconds = 0.;   // one full neighbour-list build (best of the repeats)
    double stepSeconds = 0.;    // one engine step without rebuild: contact pass + integration
    double detectionPerStep = 0.; // builds amortised over the steps run, plus the contact test
    long steps = 0, builds = 0;
    double pairs = 0.;          // listed pairs per element
  };
  static std::vector<Row> Run(const std::vector<long>& counts, int steps, int repeats);
};
