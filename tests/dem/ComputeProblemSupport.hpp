#pragma once

// Test-only plugins and helpers shared by test_ComputeProblem.cpp and test_InputErrors.cpp.
// The plugins are registered in this test executable only (the standard plugins library is
// not linked here), with names starting with "Test" so that they never clash with it.

#include "GranOO/DEM/ComputeProblem.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ComputeProblemTest {

// One call of a TestRecorder plugin.
struct Event {
  std::string tag;  // the plugin's Tag attribute
  std::string call; // "init" or "run"
  std::int64_t iteration = 0;
  double time = 0.;
  double timeStep = 0.;
};
std::vector<Event>& Events();
// Iterations at which the TestRecorder tagged `tag` ran.
std::vector<std::int64_t> RunIterations(const std::string& tag);

// The values TestProbe evaluated: for each run, the first load's total force and the first
// boundary condition's displacement.
struct Probe {
  std::int64_t iteration = 0;
  Eigen::Vector3d force, displacement;
};
std::vector<Probe>& Probes();

void ResetRecords();

// The path of a fixture of tests/dem/data/inputs.
std::string Input(const std::string& name);

// Writes a 4-sphere chain along x (radius 0.5, spacing 1) with 3 bonds, element sets xMin {0},
// xMax {3} and Middle {1, 2}, bond set Centre {1}.
void WriteSample(const std::string& path);

// A fresh directory under the system temporary directory, removed by the destructor.
class TempDir {
public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& Path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

private:
  std::filesystem::path path_;
};

// Runs a ComputeProblem quietly.
void RunProblem(const std::string& input, const std::map<std::string, std::string>& parameters);
// The what() of the Util::Error a run throws, or "<no error>".
std::string ErrorOf(const std::string& input, const std::map<std::string, std::string>& parameters);

std::string ReadText(const std::string& path);

} // namespace ComputeProblemTest
