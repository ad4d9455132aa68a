// A run above the stability limit is stopped by Check with a diagnosis and its last good state
// on disk, instead of producing garbage (issue item 9d), through the real runner and plugins.
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Plugins/StandardPlugIns.hpp"
#include "GranOO/Util/Error.hpp"

#include "CubicSample.hpp"
#include "WorkingDirectory.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

std::string Text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string Input(const std::string& timeStep) {
  return R"(<GranOO>
  <ComputeProblem TotIteration="2000" OutDir="out" TimeStep=")" + timeStep + R"("/>
  <SampleFile File="sample.gdd"/>
  <PreProcessing>
    <PlugIn Id="ConvertBondToBeam" YoungModulus="7e10" RadiusRatio="0.6" PoissonRatio="0.3"/>
  </PreProcessing>
  <Processing>
    <PlugIn Id="Check"/>
    <PlugIn Id="ResetLoad"/>
    <PlugIn Id="ApplyBondLoad" ComputeDeformationEnergy="yes"/>
    <PlugIn Id="IntegrateAccelerationLinear"/>
    <PlugIn Id="IntegrateAccelerationAngular"/>
  </Processing>
</GranOO>
)";
}

TEST(Stability, AboveTheCriticalStepCheckStopsWithADiagnosisAndTheLastGoodState) {
  ASSERT_FALSE(Plugins::StandardPlugInNames().empty());
  const fs::path dir =
      fs::temp_directory_path() / ("granoo-test-stability-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const WorkingDirectory work(dir);
  DEM::DiscreteDomain sample = DisorderedCubicSample(10, 9);
  DEM::DomainFile::Save(sample, "sample.gdd");
  // The critical step of the beam sample (the same micro parameters as the .inp).
  for (std::uint32_t b = 0; b < sample.BondCount(); ++b) sample.MakeBeam(b, 7e10, 0.3, 0.6, 0.);
  const double critical = DEM::CriticalTimeStep::EstimateStabilityLimit(sample, 100).criticalStep;

  std::ofstream("stable.inp") << Input(Text(0.5 * critical));
  EXPECT_NO_THROW(DEM::ComputeProblem("stable.inp", {}).Execute());

  std::ofstream("unstable.inp") << Input(Text(1.5 * critical));
  try {
    DEM::ComputeProblem("unstable.inp", {}).Execute();
    FAIL() << "a run at 1.5 x the critical step was not stopped";
  } catch (const Util::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("element "), std::string::npos) << message;   // which element
    EXPECT_NE(message.find("iteration"), std::string::npos) << message; // when
    EXPECT_NE(message.find("LastGood_"), std::string::npos) << message; // where the state is
    EXPECT_NE(message.find("time step"), std::string::npos) << message; // the likely cause
    std::printf("diagnosis: %s\n", message.c_str());
  }
  bool saved = false;
  for (const auto& entry : fs::directory_iterator("out"))
    if (entry.path().filename().string().rfind("LastGood_", 0) == 0) {
      const DEM::DiscreteDomain good = DEM::DomainFile::Load(entry.path().string());
      for (double x : good.Elements().position.x) ASSERT_TRUE(std::isfinite(x));
      saved = true;
    }
  EXPECT_TRUE(saved);
  std::error_code ignored;
  fs::remove_all(dir, ignored);
}

} // namespace
