#pragma once

#include "GranOO/DEM/ComputeProblem.hpp"

#include <string>

// `granoo run FILE.inp [-D name=value]... [--threads N] [--quiet] [--checkpoint-every N]
// [--restart FILE] [--check]`: the command line of a simulation (thesis §2.6.3, Appendix B),
// over DEM::ComputeProblem. A user's executable with its own plugins is the thesis's Main.cpp:
//   int main(int argc, char* argv[]) { return Run::Main(argc, argv); }
namespace Run {

struct Arguments {
  std::string input;
  DEM::ComputeProblem::Options options;
  bool help = false;
  bool check = false; // read and check everything, run nothing
};

// argv[0] is the program; Util::Error for a bad argument, before anything is read.
Arguments Parse(int argc, char* argv[]);
std::string Usage(const std::string& program);

// Parses, runs and reports: the exit status (0, 1 on an error printed to stderr, 128 + the
// signal when SIGINT or SIGTERM stopped a checkpointed run).
int Main(int argc, char* argv[]);

} // namespace Run
