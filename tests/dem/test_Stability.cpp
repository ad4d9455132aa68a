// A run above the stability limit is stopped by Check with a diagnosis and its last good state
// on disk, instead of producing garbage (issue item 9d), through the real runner and plugins.
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Plugins/StandardPlugIns.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

// A 10 x 10 x 10 disordered cubic sample with beams (as in test_Dynamics) and random velocities.
DEM::DiscreteDomain Sample() {
  const double r = 1e-3;
  const int n = 10;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1., 1.);
  DEM::DiscreteDomain d;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        d.AddSphere(2. * r * Vector3d(i, j, k) + 0.05 * r * Vector3d(u(rng), u(rng), u(rng)), r, 2500.);
  auto at = [n](int i, int j, int k) { return static_cast<std::uint32_t>((i * n + j) * n + k); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        if (i + 1 < n) d.AddBond(at(i, j, k), at(i + 1, j, k));
        if (j + 1 < n) d.AddBond(at(i, j, k), at(i, j + 1, k));
        if (k + 1 < n) d.AddBond(at(i, j, k), at(i, j, k + 1));
      }
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    d.Elements().velocity.Set(i, 1e-2 * Vector3d(u(rng), u(rng), u(rng)));
  return d;
}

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
  const fs::path dir = fs::temp_directory_path() / "granoo-test-stability";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path previous = fs::current_path();
  fs::current_path(dir);
  DEM::DiscreteDomain sample = Sample();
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
  fs::current_path(previous);
  fs::remove_all(dir);
}

} // namespace
