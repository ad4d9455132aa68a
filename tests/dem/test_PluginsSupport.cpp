#include "test_PluginsSupport.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Plugins/StandardPlugIns.hpp"
#include "GranOO/Util/Error.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace PluginsTest {

namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("granoo_plugins_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

Case::Case(const DEM::DiscreteDomain& sample, std::string body)
    : sample_(sample), body_(std::move(body)) {}

void Case::Write() {
  DEM::DomainFile::Save(sample_, dir_ / "sample.gdd");
  std::string body = body_;
  const std::string marker = "@OUT@";
  for (std::size_t at = body.find(marker); at != std::string::npos; at = body.find(marker))
    body.replace(at, marker.size(), OutDir());
  std::ofstream input(dir_ / "case.inp");
  input << "<GranOO Version=\"1.0\">\n"
        << " <SampleFile File=\"sample.gdd\"/>\n"
        << body << "\n</GranOO>\n";
}

DEM::ComputeProblem& Case::Run() {
  Write();
  DEM::ComputeProblem::Options options;
  options.quiet = true;
  problem_ = std::make_unique<DEM::ComputeProblem>(dir_ / "case.inp", options);
  problem_->Execute();
  return *problem_;
}

std::string Case::Error() {
  try {
    Run();
  } catch (const Util::Error& error) {
    return error.what();
  }
  return "<no error>";
}

std::string General(long iterations, double timeStep) {
  std::ostringstream text;
  text.precision(17);
  text << " <ComputeProblem TotIteration=\"" << iterations << "\" OutDir=\"@OUT@\"";
  if (timeStep > 0.) text << " TimeStep=\"" << timeStep << "\"";
  text << "/>\n";
  return text.str();
}

std::string Phase(const std::string& name, const std::vector<std::string>& plugins) {
  std::string text = " <" + name + ">\n";
  for (const std::string& plugin : plugins) text += "  " + plugin + "\n";
  return text + " </" + name + ">\n";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, '\t')) fields.push_back(field);
  return fields;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::vector<std::string> StandardNames() { return Plugins::StandardPlugInNames(); }

} // namespace PluginsTest
