// granoo: the command-line front end of GranOO.
//   granoo run FILE.inp [-D name=value]... [--threads N] [--quiet] ...   (Run::Main)
//   granoo info FILE.gdd [--json]
//   granoo dump FILE.gdd [--bonds] [--csv|--json]
//   granoo convert IN.gdd OUT.gdd [--text] [--gzip]
//   granoo plugins [--markdown]
//   granoo export FILE.gdd... --vtk OUT [--no-bonds]
//   granoo render FILE.gdd --out PICTURE.png [--color-by FIELD] [--view x|y|z|iso] ...
#include "Commands.hpp"

#include "GranOO/Run/RunCommand.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringDistance.hpp"

#include <iostream>
#include <string>
#include <vector>

#ifndef GRANOO_VERSION
#define GRANOO_VERSION "unknown"
#endif

namespace {

const char* const Usage =
    "usage: granoo <command> [arguments]   (granoo <command> --help for details)\n"
    "\n"
    "commands:\n"
    "  run FILE.inp [-D name=value]... [--threads N] [--quiet]\n"
    "                 runs the simulation of an input file (thesis Appendix B)\n"
    "  info FILE.gdd [--json]\n"
    "                 summarises a sample: counts, sets, bounding box, radii, clock\n"
    "  dump FILE.gdd [--bonds] [--csv|--json]\n"
    "                 one row per element (or per bond) of a sample\n"
    "  convert IN.gdd OUT.gdd [--text] [--gzip]\n"
    "                 writes a sample again, binary (default) or text, in this build's format\n"
    "  plugins [--markdown]\n"
    "                 the registered plugins and their attributes\n"
    "  export FILE.gdd... --vtk OUT [--no-bonds]\n"
    "                 converts samples or frames to VTK (.vtu, .pvd) for ParaView\n"
    "  render FILE.gdd --out PICTURE.png [--color-by FIELD] [--view x|y|z|iso]\n"
    "                 [--size WxH] [--broken-bonds]\n"
    "                 a PNG picture of a sample: shaded spheres coloured by a field\n"
    "\n"
    "  --help         prints this help\n"
    "  --version      prints the version\n";

const std::vector<std::string> Commands{"run",     "info",   "dump",  "convert",
                                        "plugins", "export", "render"};

int Fail(const std::string& message) {
  std::cerr << "granoo: error: " << message << std::endl;
  return 1;
}

} // namespace

namespace App {

Util::CommandLine ParseArguments(const std::string& command,
                                 const std::vector<std::string>& arguments,
                                 std::map<std::string, int> flags, std::size_t positionals) {
  flags.insert({{"--help", 0}, {"-h", 0}});
  std::vector<std::string> all{"granoo " + command};
  all.insert(all.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  return Util::CommandLine(all.front(), flags, static_cast<int>(argv.size()), argv.data(), 1,
                           positionals);
}

} // namespace App

int main(int argc, char* argv[]) {
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  if (arguments.empty()) {
    std::cerr << Usage;
    return 1;
  }
  const std::string& command = arguments.front();
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << Usage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "granoo " << GRANOO_VERSION << '\n';
    return 0;
  }
  // The standard plugins register themselves when their library loads: none means the
  // GranOO::Plugins library was not linked, and no input could run.
  if (DEM::PlugInFactory::Instance().Entries().empty())
    return Fail("no plugin is registered: granoo was built without the standard plugins "
                "library (GranOO::Plugins)");

  const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
  try {
    if (command == "run") {
      std::string program = "granoo run";
      std::vector<char*> runArguments{program.data()};
      for (int i = 2; i < argc; ++i) runArguments.push_back(argv[i]);
      runArguments.push_back(nullptr);
      return Run::Main(argc - 1, runArguments.data());
    }
    if (command == "info") return App::InfoCommand(rest);
    if (command == "dump") return App::DumpCommand(rest);
    if (command == "convert") return App::ConvertCommand(rest);
    if (command == "plugins") return App::PluginsCommand(rest);
    if (command == "export") return App::ExportCommand(rest);
    if (command == "render") return App::RenderCommand(rest);
    const std::string hint =
        Util::StringDistance::DidYouMean(Util::StringDistance::ClosestNames(command, Commands));
    throw Util::Error("unknown command '" + command + "'", {},
                      (hint.empty() ? std::string() : hint + ' ') + "commands: " +
                          Util::StringDistance::QuotedList(Commands) + " (see granoo --help)");
  } catch (const std::exception& error) {
    return Fail(error.what());
  }
}
