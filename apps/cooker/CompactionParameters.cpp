#include "CompactionParameters.hpp"

#include "GranOO/Util/Error.hpp"

#include <map>

void CompactionParameters::Set(const std::string& name, double value) {
  const std::map<std::string, double*> doubles = {
      {"stiffness", &contact.stiffness},
      {"dampingRatio", &contact.dampingRatio},
      {"wallFriction", &contact.wallFriction},
      {"timeStepFactor", &contact.timeStepFactor},
      {"skin", &contact.skin},
      {"gridGap", &gridGap},
      {"initialSpeed", &initialSpeed},
      {"compactionPressure", &compactionPressure},
      {"finalPressure", &finalPressure},
      {"wallMassLayers", &wallMassLayers},
      {"shearAmplitude", &shearAmplitude},
      {"shearPeriod", &shearPeriod},
      {"compactionDrag", &compactionDrag},
      {"servoTime", &servoTime},
      {"servoRateMax", &servoRateMax},
      {"growthRate", &growthRate},
      {"growthPressure", &growthPressure},
      {"forceTolerance", &forceTolerance},
      {"positionTolerance", &positionTolerance},
      {"checkInterval", &checkInterval},
      {"compressKineticRatio", &compressKineticRatio},
      {"maxTime", &maxTime},
      {"settleDrag", &settleDrag},
      {"pressureTolerance", &pressureTolerance},
      {"settleKineticRatio", &settleKineticRatio},
  };
  if (auto it = doubles.find(name); it != doubles.end()) {
    *it->second = value;
    return;
  }
  if (name == "shearCycles") shearCycles = static_cast<int>(value);
  else if (name == "fitIterations") fitIterations = static_cast<int>(value);
  else if (name == "minimiserSteps") minimiserSteps = static_cast<long>(value);
  else {
    std::string known = "shearCycles, fitIterations, minimiserSteps";
    for (const auto& [key, pointer] : doubles) known += ", " + key;
    throw Util::Error("unknown compaction parameter '" + name + "'", {}, "known: " + known);
  }
}
