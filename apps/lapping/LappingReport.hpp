#pragma once

#include "LappingAnalysis.hpp"
#include "LappingScene.hpp"

#include <map>
#include <string>

namespace Lapping {

// What one run wrote: DIR/results.json (the keys of docs/lapping.md: c90, decay, amplitude,
// cracks, rms, pv, peak_force, preload_force, top_wall_drop, elements, steps, seconds and the
// rest of the analysis, the scene's parameters and the run's own results under "run") and
// the figures (plot_lapping.py, run with /usr/bin/python3; a missing matplotlib is reported,
// not fatal), with the pictures of the scene (RenderScene). Returns whether the figures were
// drawn.
struct LappingReport {
  struct Input {
    const SceneOptions* options = nullptr;
    const LappingScene* scene = nullptr;
    const LappingAnalysis* analysis = nullptr;
    const std::map<std::string, std::string>* runResults = nullptr; // ComputeProblem's (JSON)
    double seconds = 0.;
    double elementRadius = 0.;
  };
  static bool Write(const std::string& dir, const Input& in);

private:
  // DIR/scene.png (Fig 4.5) and DIR/final.png (the wear and the cracks), when `granoo` is
  // installed beside this program.
  static void RenderScene(const std::string& dir, long iterations);
};

} // namespace Lapping
