#pragma once

// Helpers of the standard plugins' tests (test_Plugins*.cpp): temporary directories, tiny
// samples written to .gdd files, and .inp files run through DEM::ComputeProblem.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace PluginsTest {

// A fresh directory under the system temporary directory, removed by the destructor.
class TempDir {
public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

private:
  std::filesystem::path path_;
};

// An input file around a sample: Run() writes sample.gdd and case.inp into a temporary
// directory and executes them. `body` is everything inside <GranOO> after <SampleFile>.
class Case {
public:
  Case(const DEM::DiscreteDomain& sample, std::string body);
  // Executes the problem (quietly) and returns it for inspection of its final domain.
  DEM::ComputeProblem& Run();
  // The what() of the Util::Error the run throws, or "<no error>".
  std::string Error();
  std::string Path(const std::string& name) const { return dir_ / name; }
  std::string OutDir() const { return dir_ / "out"; }

private:
  void Write();
  TempDir dir_;
  DEM::DiscreteDomain sample_;
  std::string body_;
  std::unique_ptr<DEM::ComputeProblem> problem_;
};

// <ComputeProblem TotIteration="n" OutDir="@OUT@" TimeStep="dt"/> (no TimeStep when dt <= 0);
// Case replaces @OUT@ with the absolute path OutDir().
std::string General(long iterations, double timeStep);
// <name> (PreProcessing, Processing, PostProcessing) holding the given full tags.
std::string Phase(const std::string& name, const std::vector<std::string>& plugins);

std::string ReadText(const std::string& path);
// The tab-separated fields of one line.
std::vector<std::string> Fields(const std::string& line);
std::vector<std::string> Lines(const std::string& text);

// The standard plugin library's canonical names (also keeps the library linked).
std::vector<std::string> StandardNames();

} // namespace PluginsTest
