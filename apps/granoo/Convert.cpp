#include "Commands.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <iostream>

namespace App {
namespace {

const char* const ConvertUsage =
    "usage: granoo convert IN.gdd OUT.gdd [--text] [--gzip]\n"
    "\n"
    "Writes the sample (or checkpoint, with its run state) IN.gdd again as OUT.gdd in this\n"
    "build's format: binary by default (compact and fast, read on machines of the same kind),\n"
    "or text with --text (readable, and read by any build on any machine). Any older .gdd\n"
    "version loads; OUT.gdd is written atomically and may be IN.gdd itself.\n"
    "\n"
    "  --text   the text encoding\n"
    "  --gzip   gzip-compressed (either encoding)\n"
    "  --help   prints this help\n";

} // namespace

int ConvertCommand(const std::vector<std::string>& arguments) {
  const Util::CommandLine a =
      ParseArguments("convert", arguments, {{"--text", 0}, {"--gzip", 0}}, 2);
  if (a.Has("--help") || a.Has("-h")) {
    std::cout << ConvertUsage;
    return 0;
  }
  if (a.Positionals().size() != 2)
    throw Util::Error("give the file to read and the file to write", {},
                      "usage: granoo convert IN.gdd OUT.gdd [--text] [--gzip]");
  using DEM::DomainFile;
  DEM::RunState state;
  const DEM::DiscreteDomain domain = DomainFile::Load(a.Positionals()[0], &state);
  DomainFile::Save(domain, a.Positionals()[1],
                   a.Has("--gzip") ? DomainFile::Compression::Gzip : DomainFile::Compression::None,
                   &state,
                   a.Has("--text") ? DomainFile::Encoding::Text : DomainFile::Encoding::Binary);
  return 0;
}

} // namespace App
