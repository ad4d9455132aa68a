#pragma once

// granoo-calibrate's command line: its options and their conversion, every value checked
// before a sample is read or a run starts (shared with the command-line fuzz target,
// tests/fuzz).
#include "Calibration.hpp"
#include "SampleTests.hpp"

#include "GranOO/Util/CommandLine.hpp"

namespace Calibrate {

Util::CommandLine ParseArguments(int argc, char* argv[]);

// What a calibration is asked for; cores: the --threads default.
Targets TargetsOf(const Util::CommandLine& a);
Settings SettingsOf(const Util::CommandLine& a, int cores);
ElasticEnds EndsOf(const Util::CommandLine& a);
// --out, a folder name the report's scripts can quote.
std::string OutOf(const Util::CommandLine& a);

// --measure E R [--micro-poisson P] [--micro-strength S]: the micro parameters of the
// elastic test alone (failureStress 0 without --micro-strength).
MicroParameters MeasuredOf(const Util::CommandLine& a);

} // namespace Calibrate
