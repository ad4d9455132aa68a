// libFuzzer target: the .inp reader, from the XML up to every plugin's attribute parsing and
// checks (DEM::ComputeProblem::Check: the input, its sample, the plugins' ReadXml, the disk
// check), with a small sample beside the input. Any Util::Error (or other std::exception) is a
// correct answer to a bad input; a crash, a sanitizer report, a leak or a hang is a finding.
#include "FuzzWorkspace.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Plugins/StandardPlugIns.hpp"
#include "GranOO/Util/Logger.hpp"

#include <exception>

namespace {

// Four spheres in a row tied by three bonds, with the sets the examples name.
void WriteSample() {
  DEM::DiscreteDomain d;
  for (int i = 0; i < 4; ++i) d.AddSphere(Eigen::Vector3d(2e-3 * i, 0., 0.), 1e-3, 2500.);
  for (std::uint32_t i = 0; i < 3; ++i) d.AddBond(i, i + 1);
  d.CreateElementSet("xMin").Add(0);
  d.CreateElementSet("xMax").Add(3);
  auto& radius = d.CreateElementSet("radius");
  for (std::uint32_t i = 0; i < 4; ++i) radius.Add(i);
  for (const char* name : {"sample.gdd", "cylinder.gdd"})
    DEM::DomainFile::Save(d, Fuzz::Workspace() + "/" + name);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (Plugins::StandardPlugInNames().empty()) std::abort(); // keeps the plugins linked
  Util::Logger::SetLevel(Util::Logger::Level::Error);
  WriteSample();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = Fuzz::WriteFile("input.inp", data, size);
  DEM::ComputeProblem::Options options;
  options.quiet = true;
  try {
    DEM::ComputeProblem problem(path, options);
    problem.Check();
  } catch (const std::exception&) {
  }
  return 0;
}
