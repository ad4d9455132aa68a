// my-granoo: the thesis's Main.cpp pattern (thesis §2.6.3). main() only hands the command line
// (FILE.inp [-D name=value]... [--threads N] [--quiet] ..., the same as `granoo run`) to
// Run::Main, whose DEM::ComputeProblem reads the input, loads the sample and runs the plugin
// sequences. The standard plugins (libGranOOPlugins)
// and the plugins compiled into this executable (ApplyGravity.cpp) register themselves when the
// program starts, so nothing else is needed here.
#include "GranOO/Run/RunCommand.hpp"

int main(int argc, char* argv[]) { return Run::Main(argc, argv); }
