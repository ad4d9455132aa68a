#include "GranOO/Run/RunCommand.hpp"

#include "GranOO/Util/CommandLine.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/Logger.hpp"
#include "GranOO/Util/XmlDocument.hpp"

#include <filesystem>
#include <iostream>

namespace Run {

std::string Usage(const std::string& program) {
  return "usage: " + program +
         " FILE.inp [-D name=value]... [--threads N] [--quiet]\n"
         "       [--checkpoint-every N] [--restart OutDir/checkpoint.gdd] [--check] [--help]\n"
         "\n"
         "Runs the simulation described by the input file FILE.inp (thesis Appendix B).\n"
         "\n"
         "  -D name=value   sets the parameter ${name} (overrides <Parameter Name=\"name\"/>);\n"
         "                  also written -Dname=value; may be repeated\n"
         "  --threads N     number of OpenMP threads (default: the OpenMP default)\n"
         "  --quiet         no progress line, no informational messages, no result lines\n"
         "  --checkpoint-every N\n"
         "                  writes OutDir/checkpoint.gdd every N iterations and on SIGINT or\n"
         "                  SIGTERM (then stops, exit status 128 + the signal)\n"
         "  --restart FILE  continues the run that wrote the checkpoint FILE, from its\n"
         "                  iteration (same input; the output files are continued)\n"
         "  --check         reads and checks the input, its sample and its plugins, then\n"
         "                  stops without running or writing anything\n"
         "  --help          prints this help\n"
         "\n"
         "Results are written to OutDir/results.json and printed as 'key = value'.\n";
}

Arguments Parse(int argc, char* argv[]) {
  const Util::CommandLine line(
      argc > 0 && argv[0] ? std::filesystem::path(argv[0]).filename().string() : "granoo run",
      {{"-D", Util::CommandLine::Repeatable}, {"--threads", 1}, {"--quiet", 0}, {"-q", 0},
       {"--help", 0}, {"-h", 0}, {"--check", 0}, {"--checkpoint-every", 1}, {"--restart", 1}},
      argc, argv, 1, 1);
  Arguments parsed;
  parsed.help = line.Has("--help") || line.Has("-h");
  if (parsed.help) return parsed;
  parsed.check = line.Has("--check");
  DEM::ComputeProblem::Options& options = parsed.options;
  options.quiet = line.Has("--quiet") || line.Has("-q");
  for (const std::string& assignment : line.All("-D")) {
    const auto [name, value] = Util::XmlDocument::ParseOverride(assignment);
    options.parameters[name] = value;
  }
  if (line.Has("--threads")) options.threads = line.Threads(1);
  options.checkpointEvery = line.Integer("--checkpoint-every", 0, 1, 1'000'000'000'000'000'000L);
  options.restartFile = line.Text("--restart", std::string());
  if (line.Has("--restart") && options.restartFile.empty())
    throw Util::Error("--restart needs the checkpoint's path", {},
                      "e.g. --restart out/checkpoint.gdd");
  if (line.Positionals().empty())
    throw Util::Error("no input file given", {}, "usage: FILE.inp [-D name=value]... (see --help)");
  parsed.input = line.Positionals().front();
  return parsed;
}

int Main(int argc, char* argv[]) {
  const std::string program =
      argc > 0 && argv[0] ? std::filesystem::path(argv[0]).filename().string() : "granoo";
  try {
    const Arguments arguments = Parse(argc, argv);
    if (arguments.help) {
      std::cout << Usage(program);
      return 0;
    }
    // --quiet also silences the informational log lines of the plugins (warnings remain).
    if (arguments.options.quiet && Util::Logger::IsEnabled(Util::Logger::Level::Info))
      Util::Logger::SetLevel(Util::Logger::Level::Warning);
    DEM::ComputeProblem problem(arguments.input, arguments.options);
    if (arguments.check) {
      problem.Check();
      std::cout << arguments.input << ": no error found\n";
      return 0;
    }
    problem.Execute();
    if (const int signal = problem.InterruptedBy()) {
      std::cerr << program << ": stopped by signal " << signal << " at iteration "
                << problem.Domain().iteration << "; checkpoint '" << problem.CheckpointPath()
                << "' written. Continue with: " << program << ' ' << arguments.input
                << " --restart " << problem.CheckpointPath() << " (and the same -D options)"
                << std::endl;
      return 128 + signal;
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "granoo: error: " << error.what() << std::endl;
  }
  return 1;
}

} // namespace Run
