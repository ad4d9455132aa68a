#include "LappingReport.hpp"

#include "PlotLapping.hpp"

#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Json.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace Lapping {

namespace {

using Util::Json;

std::string N(double v) { return Json::Number(v); }

} // namespace

bool LappingReport::Write(const std::string& dir, const Input& in) {
  const LappingAnalysis& a = *in.analysis;
  const SceneOptions& o = *in.options;
  const auto run = [&](const std::string& key) {
    const auto it = in.runResults->find(key);
    return it == in.runResults->end() ? std::string("null") : it->second;
  };
  std::ostringstream j;
  j << "{\n"
    << "  \"c90\": " << N(a.c90) << ",\n"
    << "  \"c90_spread\": " << N(a.c90Spread) << ",\n"
    << "  \"c90_trend\": " << N(a.c90Trend) << ",\n"
    << "  \"c90_stable\": " << (a.c90Stable ? "true" : "false") << ",\n"
    << "  \"c90_final\": " << N(a.c90Final) << ",\n"
    << "  \"c90_likelihood\": " << N(a.c90Likelihood) << ",\n"
    << "  \"c90_empirical\": " << N(a.c90Empirical) << ",\n"
    << "  \"decay\": " << N(a.decay) << ",\n"
    << "  \"decay_likelihood\": " << N(a.decayLikelihood) << ",\n"
    << "  \"amplitude\": " << N(a.amplitude) << ",\n"
    << "  \"r_squared\": " << N(a.rSquared) << ",\n"
    << "  \"cracks\": " << N(a.cracks) << ",\n"
    << "  \"rms\": " << N(a.rms) << ",\n"
    << "  \"pv\": " << N(a.pv) << ",\n"
    << "  \"rms_initial\": " << N(a.rmsInitial) << ",\n"
    << "  \"pv_initial\": " << N(a.pvInitial) << ",\n"
    << "  \"rms_lines\": " << N(a.rmsLines) << ",\n"
    << "  \"pv_lines\": " << N(a.pvLines) << ",\n"
    << "  \"peak_force\": " << N(a.peakForce) << ",\n"
    << "  \"preload_force\": " << run("top_wall_preload") << ",\n"
    << "  \"peaks\": " << a.peaks.size() << ",\n"
    << "  \"quiet_peaks\": " << a.QuietPeaks() << ",\n"
    << "  \"quiet_peak_duration\": " << N(a.quietDuration) << ",\n"
    << "  \"quiet_peak_duration_spread\": " << N(a.quietDurationSpread) << ",\n"
    << "  \"quiet_peak_travel_over_radius\": " << N(a.quietTravelOverRadius) << ",\n"
    << "  \"top_wall_drop\": " << N(a.topWallDrop) << ",\n"
    << "  \"wall_stage_start\": " << N(a.stageStart) << ",\n"
    << "  \"wall_stage_end\": " << N(a.stageEnd) << ",\n"
    << "  \"elements\": " << in.scene->domain.ElementCount() << ",\n"
    << "  \"abrasives\": " << in.scene->abrasives << ",\n"
    << "  \"steps\": " << in.scene->iterations << ",\n"
    << "  \"time_step\": " << N(in.scene->timeStep) << ",\n"
    << "  \"stability_fraction\": " << N(in.scene->timeStep / in.scene->stabilityLimit) << ",\n"
    << "  \"seconds\": " << N(in.seconds) << ",\n"
    << "  \"ns_per_element_step\": " << run("ns_per_element_step") << ",\n"
    << "  \"element_radius\": " << N(in.elementRadius) << ",\n"
    << "  \"wear_removed\": " << run("wear_removed") << ",\n"
    << "  \"parameters\": {\"preload_kg\": " << N(o.preloadForce ? 0. : o.preloadMass.value_or(1.6))
    << ", \"preload_force\": " << N(o.preloadForce.value_or(0.)) << ", \"tool_speed\": "
    << N(o.toolSpeed) << ", \"abrasive_radius\": " << N(o.abrasiveRadius)
    << ", \"abrasive_mode\": " << Json::String(o.mode) << ", \"duration\": " << N(o.duration)
    << ", \"seed\": " << o.seed << ", \"time_step_ratio\": " << N(o.timeStepRatio)
    << ", \"viscosity\": " << N(o.viscosity) << "},\n"
    << "  \"peak_list\": [";
  for (std::size_t k = 0; k < a.peaks.size(); ++k)
    j << (k ? ", " : "") << "[" << N(a.peaks[k].start) << ", " << N(a.peaks[k].end) << ", "
      << N(a.peaks[k].force) << ", " << (a.peaks[k].damaging ? 1 : 0) << "]";
  j << "],\n  \"run\": {";
  bool first = true;
  for (const auto& [key, value] : *in.runResults) {
    j << (first ? "" : ", ") << Json::String(key) << ": " << value;
    first = false;
  }
  j << "}\n}\n";
  Util::WriteFileAtomically(dir + "/results.json", j.str());
  Util::WriteFileAtomically(dir + "/plot_lapping.py", PlotLappingScript);
  const std::string command = "/usr/bin/python3 '" + dir + "/plot_lapping.py' '" + dir + "'";
  const bool plotted = std::system(command.c_str()) == 0;
  RenderScene(dir, in.scene->iterations);
  return plotted;
}

void LappingReport::RenderScene(const std::string& dir, long iterations) {
  // `granoo render`, installed beside this program: the scene seen along Z (Fig 4.5: the block
  // above its abrasives, the tool's edge below) and its final state with its cracks.
  const std::filesystem::path granoo =
      std::filesystem::read_symlink("/proc/self/exe").parent_path() / "granoo";
  if (!std::filesystem::exists(granoo)) return;
  char final[32];
  std::snprintf(final, sizeof final, "Final_%08ld.gdd", iterations);
  const std::string render = "'" + granoo.string() + "' render ";
  std::system((render + "'" + dir + "/scene.gdd' --out '" + dir +
               "/scene.png' --view z --color-by set:Abrasive --size 900x700 > /dev/null 2>&1")
                  .c_str());
  std::system((render + "'" + dir + "/" + final + "' --out '" + dir +
               "/final.png' --view z --color-by set:Wear --broken-bonds --size 900x700 "
               "> /dev/null 2>&1")
                  .c_str());
}

} // namespace Lapping
