#pragma once

#include "Calibration.hpp"

#include <string>

namespace Calibrate {

struct ReportInput {
  std::string samplePath;
  const SampleTests* tests = nullptr;
  Targets targets;
  Settings settings;
  const Outcome* outcome = nullptr;
};

// Writes, in directory out (created): calibration.json (the micro parameters under the keys
// young_modulus, poisson_ratio, radius_ratio, density, failure_stress, the measured
// macroscopic values, the targets), beams.xml (the ConvertBondToBeam and SetDensity lines),
// parameters.txt (the same as granoo -D options), runs.csv, report.md, and the PNG plots made by
// plot_calibration.py (a warning, not an error, when python3/matplotlib is missing). Every
// file is written atomically.
void WriteReport(const std::string& out, const ReportInput& input);

// "the <step> step missed its tolerance: <quantity> = <reached>, wanted <wanted> within <t>".
std::string MissText(const Miss& miss);

} // namespace Calibrate
