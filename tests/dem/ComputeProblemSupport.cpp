#include "ComputeProblemSupport.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace ComputeProblemTest {

namespace fs = std::filesystem;

std::vector<Event>& Events() {
  static std::vector<Event> events;
  return events;
}

std::vector<std::int64_t> RunIterations(const std::string& tag) {
  std::vector<std::int64_t> iterations;
  for (const Event& event : Events())
    if (event.tag == tag && event.call == "run") iterations.push_back(event.iteration);
  return iterations;
}

std::vector<Probe>& Probes() {
  static std::vector<Probe> probes;
  return probes;
}

void ResetRecords() {
  Events().clear();
  Probes().clear();
}

namespace {

// Records its Init and Run calls with the clock it sees.
class TestRecorder : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override { tag_ = element.Get("Tag", ""); }
  void Init(DEM::ComputeProblem& problem) override { Record("init", problem); }
  void Run(DEM::ComputeProblem& problem) override { Record("run", problem); }

private:
  void Record(const std::string& call, DEM::ComputeProblem& problem) {
    const DEM::DiscreteDomain& d = problem.Domain();
    Events().push_back({tag_, call, d.iteration, d.time, d.timeStep});
  }
  std::string tag_;
};

// A required double (with a unit) and an optional int; stores them as results.
class TestRequired : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    value_ = element.Get<double>("Value");
    count_ = element.Get<int>("Count", 1);
  }
  void Run(DEM::ComputeProblem& problem) override {
    problem.SetResult("TestRequired.Value", value_);
    problem.SetResult("TestRequired.Count", static_cast<double>(count_));
  }

private:
  double value_ = 0.;
  int count_ = 1;
};

// Sets results of each kind.
class TestResults : public DEM::PlugIn {
public:
  void Run(DEM::ComputeProblem& problem) override {
    problem.SetResult("answer", 42.);
    problem.SetResult("sum", 0.1 + 0.2);
    problem.SetResult("tiny", 1.25e-300);
    problem.SetResult("label", std::string("he said \"hi\"\\\n"));
    problem.SetResult("iterations", static_cast<double>(problem.Domain().iteration));
    problem.SetResult("time", problem.Domain().time);
  }
};

// Sets the time step, as ComputeOptimalTimeStep does.
class TestSetTimeStep : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    timeStep_ = element.Get<double>("TimeStep", 0.25);
  }
  void Run(DEM::ComputeProblem& problem) override { problem.Domain().timeStep = timeStep_; }

private:
  double timeStep_ = 0.25;
};

// Evaluates the first load and the first boundary condition at each run.
class TestProbe : public DEM::PlugIn {
public:
  void Run(DEM::ComputeProblem& problem) override {
    Probe probe;
    probe.iteration = problem.Domain().iteration;
    probe.force = problem.Evaluate(problem.Loads().at(0).totalForce);
    probe.displacement = problem.Evaluate(problem.BoundaryConditions().at(0).displacement);
    Probes().push_back(probe);
  }
};

// Fails at iteration At.
class TestThrow : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override { at_ = element.Get<int>("At", 0); }
  void Run(DEM::ComputeProblem& problem) override {
    if (problem.Domain().iteration == at_) throw std::runtime_error("boom");
  }

private:
  int at_ = 0;
};

// A plugin that declares it cannot be checkpointed.
class TestUncheckpointable : public DEM::PlugIn {
public:
  void Run(DEM::ComputeProblem&) override {}
  std::string CheckpointLimitation() const override { return "it keeps a secret (test only)"; }
};

class Noop : public DEM::PlugIn {
public:
  void Run(DEM::ComputeProblem&) override {}
};

} // namespace

GRANOO_REGISTER_PLUGIN(TestRecorder, "TestRecorder", ({"TestRecorder3D"}),
                       "Records its Init and Run calls (test only)",
                       ({{"Tag", "string", "", "", "label of the records"}}));
GRANOO_REGISTER_PLUGIN(TestRequired, "TestRequired", ({}),
                       "Stores a required value as a result (test only)",
                       ({{"Value", "double", std::nullopt, "Pa", "a required value"},
                         {"Count", "int", "1", "", "an optional count"}}));
GRANOO_REGISTER_PLUGIN(TestResults, "TestResults", ({}), "Sets results (test only)", ({}));
GRANOO_REGISTER_PLUGIN(TestSetTimeStep, "TestSetTimeStep", ({}),
                       "Sets the time step (test only)",
                       ({{"TimeStep", "double", "0.25", "s", "the time step to set"}}));
GRANOO_REGISTER_PLUGIN(TestProbe, "TestProbe", ({}),
                       "Evaluates the first load and boundary condition (test only)", ({}));
GRANOO_REGISTER_PLUGIN(TestThrow, "TestThrow", ({}), "Throws at an iteration (test only)",
                       ({{"At", "int", "0", "", "the iteration"}}));
GRANOO_REGISTER_PLUGIN(TestUncheckpointable, "TestUncheckpointable", ({}),
                       "Cannot be checkpointed (test only)", ({}));

namespace {
// A stand-in "ApplyLoad" so that the misspelling "ApplyLoda" has its intended neighbour; the
// standard plugin is used instead when its library happens to be loaded.
const bool applyLoadStandIn = [] {
  DEM::PlugInFactory& factory = DEM::PlugInFactory::Instance();
  if (!factory.Has("ApplyLoad"))
    factory.Register({"ApplyLoad", {}, "stand-in (test only)", {},
                      DEM::PlugInFactory::CreatorOf<Noop>()});
  return true;
}();
} // namespace

std::string Input(const std::string& name) {
  return std::string(GRANOO_TEST_DATA_DIR) + "/inputs/" + name;
}

void WriteSample(const std::string& path) {
  DEM::DiscreteDomain domain;
  for (int i = 0; i < 4; ++i) domain.AddSphere(Eigen::Vector3d(i, 0., 0.), 0.5, 2500.);
  for (std::uint32_t i = 0; i < 3; ++i) domain.AddBond(i, i + 1);
  domain.CreateElementSet("xMin").Add(0);
  domain.CreateElementSet("xMax").Add(3);
  DEM::ElementSet& middle = domain.CreateElementSet("Middle");
  middle.Add(1);
  middle.Add(2);
  domain.CreateBondSet("Centre").Add(1);
  DEM::DomainFile::Save(domain, path);
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("granoo_cp_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

void RunProblem(const std::string& input, const std::map<std::string, std::string>& parameters) {
  DEM::ComputeProblem::Options options;
  options.parameters = parameters;
  options.quiet = true;
  DEM::ComputeProblem problem(input, options);
  problem.Execute();
}

std::string ErrorOf(const std::string& input,
                    const std::map<std::string, std::string>& parameters) {
  try {
    RunProblem(input, parameters);
  } catch (const Util::Error& error) {
    return error.what();
  }
  return "<no error>";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

} // namespace ComputeProblemTest
