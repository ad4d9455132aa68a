#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace Cluster {
class Ranks;
}

namespace Lapping {

// The parametric study of thesis Table 4.8 over several seeds (a seed places the abrasives;
// with blockSeeds it also cooks the block): each (run, seed) is one `granoo-lapping run` in
// out/<run>/seed<S>, `jobs` at a time, skipped when its results.json exists (resumable), with a
// checkpoint every checkpointEvery steps from which a stopped or killed run continues; then
// campaign_lapping.py writes out/table.md (our Table 4.9 beside the thesis's), out/trends.md
// (Table 4.10) and the figures.
struct CampaignRun {
  std::string name;       // reference, pressure-minus, ...
  std::string thesisName; // référence, pression -, ...
  double preloadKg = 1.6, rpm = 15., abrasiveRadius = 10e-6, duration = 1e-3;
  long abrasives = 7;
};

struct CampaignOptions {
  std::string block, out, program; // program: this executable, for the runs
  std::vector<std::string> runs;   // names, empty: all
  long seeds = 3, keySeeds = 3;    // keySeeds: the reference and the abrasive-radius series
  bool blockSeeds = false;
  double blockSize = 150e-6, blockRadius = 4.7e-6; // for blockSeeds
  long jobs = 1;
  int threads = 1;                 // per job
  double durationScale = 1.;       // shortens every run (tests)
  std::string extra;               // further `run` options, e.g. "--time-step-ratio 0.3"
  std::int64_t checkpointEvery = 0; // steps, 0: no checkpoints
};

struct LappingCampaign {
  // Table 4.8 (the counts of abrasives as printed: 7, 13, 19, and 28 and 3 of §4.4.5; "vitesse
  // -" to 2.5 ms, the others to 1 ms, thesis §4.4.4).
  static const std::vector<CampaignRun>& Table48();
  // Util::Error for an unknown run name or a run that fails (its log named). SIGINT or SIGTERM
  // is passed on to the running runs, which checkpoint and stop: returns that signal (else 0).
  // The runs are shared among `ranks` (docs/scaling.md); the root writes the tables.
  static int Execute(const CampaignOptions& options, const Cluster::Ranks& ranks);
};

} // namespace Lapping
