#include "Commands.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/VtkCollection.hpp"
#include "GranOO/DEM/VtkFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <cstdio>
#include <iostream>

namespace App {
namespace {

const char* const ExportUsage =
    "usage: granoo export FILE.gdd... --vtk OUT [--no-bonds]\n"
    "\n"
    "Converts .gdd files (samples, or the SaveDomain frames of a run) to VTK XML unstructured\n"
    "grids for ParaView, the format of the SaveVTK plugin (docs/output-formats.md): elements as\n"
    "points with Radius, Velocity, AngularVelocity, Displacement and one Set_<name> array (0/1)\n"
    "per element set; bonds as line cells with AxialForce, StressRatio and Broken.\n"
    "One FILE.gdd gives OUT (\".vtu\" is appended unless OUT ends with it). Several give the\n"
    "frames OUT_<iteration>.vtu and the collection OUT.pvd over their times, in the order given.\n"
    "\n"
    "  --vtk OUT    the output file (one input) or prefix (several inputs)\n"
    "  --no-bonds   elements only\n"
    "  --help       prints this help\n";

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

} // namespace

int ExportCommand(const std::vector<std::string>& arguments) {
  const Util::CommandLine a = ParseArguments("export", arguments,
                                             {{"--vtk", 1}, {"--no-bonds", 0}}, SIZE_MAX);
  if (a.Has("--help") || a.Has("-h")) {
    std::cout << ExportUsage;
    return 0;
  }
  const std::vector<std::string>& files = a.Positionals();
  if (files.empty())
    throw Util::Error("no .gdd file given", {}, "usage: granoo export FILE.gdd... --vtk OUT");
  const std::string out = a.Text("--vtk", std::string());
  if (out.empty())
    throw Util::Error("no output given", {}, "add --vtk OUT (the .vtu file to write)");
  DEM::VtkFile::Options options;
  options.bonds = !a.Has("--no-bonds");

  DEM::VtkFile vtk;
  if (files.size() == 1) {
    const std::string path = EndsWith(out, ".vtu") ? out : out + ".vtu";
    vtk.Save(DEM::DomainFile::Load(files.front()), path, options);
    std::cout << path << '\n';
    return 0;
  }
  DEM::VtkCollection collection(out + ".pvd");
  for (const std::string& file : files) {
    const DEM::DiscreteDomain domain = DEM::DomainFile::Load(file);
    char number[24];
    std::snprintf(number, sizeof number, "_%08lld", static_cast<long long>(domain.iteration));
    const std::string path = out + number + ".vtu";
    vtk.Save(domain, path, options);
    collection.Add(domain.time, path);
  }
  std::cout << collection.Path() << '\n';
  return 0;
}

} // namespace App
