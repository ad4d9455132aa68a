#include "LappingRun.hpp"

#include "LappingInput.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Util/AtomicFile.hpp"

#include <chrono>
#include <filesystem>

namespace Lapping {

LappingRun LappingRun::Execute(const LappingScene& scene, const std::string& out, int threads,
                               bool quiet, const RunCheckpoints& checkpoints) {
  std::filesystem::create_directories(out);
  const std::string out_ = std::filesystem::absolute(out).string();
  DEM::DomainFile::Save(scene.domain, out_ + "/scene.gdd");
  Util::WriteFileAtomically(out_ + "/Lapping.inp", LappingInputTemplate);
  DEM::ComputeProblem::Options options;
  options.parameters = scene.parameters;
  options.parameters["sample"] = "scene.gdd";
  options.parameters["out"] = out_;
  options.threads = threads;
  options.quiet = quiet;
  options.checkpointEvery = checkpoints.every;
  if (checkpoints.restart) options.restartFile = out_ + "/checkpoint.gdd";
  std::string defines;
  for (const auto& [name, value] : options.parameters) defines += "-D " + name + "=" + value + "\n";
  Util::WriteFileAtomically(out_ + "/parameters.txt", defines);
  const auto start = std::chrono::steady_clock::now();
  DEM::ComputeProblem problem(out_ + "/Lapping.inp", options);
  problem.Execute();
  LappingRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.results = problem.Results();
  run.interruptedBy = problem.InterruptedBy();
  return run;
}

} // namespace Lapping
