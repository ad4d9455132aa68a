#pragma once

#include <string>

namespace Lapping {

// The calibrated beams of the block (thesis §3.4-3.6) and the silica they stand for: read from
// a granoo-calibrate calibration.json or examples/micro-parameters.json (the same keys); the
// macroscopic E and nu are the file's "targets" when it has them (calibration.json), else fused
// silica's (72.5 GPa, 0.17).
struct MicroParameters {
  double youngModulus = 0., poissonRatio = 0., radiusRatio = 0., density = 0., failureStress = 0.;
  double bendingSection = 0.; // optional key "bending_section" (the Beam law's BendingSection)
  double macroYoungModulus = 72.5e9, macroPoissonRatio = 0.17;
  std::string source; // the file, or "built-in" (examples/micro-parameters.json at build time)

  // Util::Error naming the file and the key for a missing file, bad JSON, or a missing or
  // non-physical value.
  static MicroParameters Read(const std::string& path);
  static MicroParameters BuiltIn();
};

} // namespace Lapping
