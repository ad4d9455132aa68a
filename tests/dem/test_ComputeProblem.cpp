// DEM::ComputeProblem: sequencing, IterLoop, the clock convention, parameters, loads and
// boundary conditions, results.json and the Run(argc, argv) entry point. The plugins used are
// the test-only ones of ComputeProblemSupport.cpp.
#include "ComputeProblemSupport.hpp"
#include "WorkingDirectory.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/Run/RunCommand.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

namespace fs = std::filesystem;
using namespace ComputeProblemTest;

class ComputeProblemTest : public ::testing::Test {
protected:
  void SetUp() override {
    ResetRecords();
    WriteSample(temp / "sample.gdd");
  }
  std::map<std::string, std::string> Parameters() const {
    return {{"out", temp / "out"}, {"sample", temp / "sample.gdd"}};
  }
  TempDir temp;
};

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(ComputeProblemTest, SequencesInitPreProcessingProcessingAndPostProcessing) {
  RunProblem(Input("sequence.inp"), Parameters());
  const std::vector<Event>& events = Events();
  // Every Init first, in input order, before any Run.
  ASSERT_GE(events.size(), 4u);
  const std::vector<std::string> initOrder{"pre", "each", "loop", "post"};
  for (std::size_t i = 0; i < initOrder.size(); ++i) {
    EXPECT_EQ(events[i].call, "init");
    EXPECT_EQ(events[i].tag, initOrder[i]);
  }
  // Then PreProcessing once, the Processing sequence 10 times, PostProcessing once.
  EXPECT_EQ(events[4].tag, "pre");
  EXPECT_EQ(events[4].call, "run");
  EXPECT_EQ(RunIterations("pre"), std::vector<std::int64_t>{0});
  EXPECT_EQ(RunIterations("each"), (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(RunIterations("loop"), (std::vector<std::int64_t>{0, 3, 6, 9}));
  EXPECT_EQ(RunIterations("post"), std::vector<std::int64_t>{10});
  EXPECT_EQ(events.back().tag, "post");
  // Within an iteration the Processing plugins run in input order.
  std::vector<std::string> firstIteration;
  for (const Event& event : events)
    if (event.call == "run" && event.iteration == 0 && event.tag != "pre")
      firstIteration.push_back(event.tag);
  EXPECT_EQ(firstIteration, (std::vector<std::string>{"each", "loop"}));
}

TEST_F(ComputeProblemTest, PluginsOfIterationNSeeIterationNAndTimeNDt) {
  RunProblem(Input("sequence.inp"), Parameters());
  int seen = 0;
  for (const Event& event : Events()) {
    if (event.call != "run") continue;
    EXPECT_DOUBLE_EQ(event.timeStep, 0.5);
    EXPECT_DOUBLE_EQ(event.time, 0.5 * static_cast<double>(event.iteration)) << event.tag;
    ++seen;
  }
  EXPECT_EQ(seen, 1 + 10 + 4 + 1);
  // PostProcessing sees the clock after the last step: iteration 10, time 10 dt.
  EXPECT_EQ(Events().back().iteration, 10);
  EXPECT_DOUBLE_EQ(Events().back().time, 5.0);
}

TEST_F(ComputeProblemTest, ParameterOverrideReplacesTheDefault) {
  std::map<std::string, std::string> parameters = Parameters();
  parameters["every"] = "4";
  RunProblem(Input("sequence.inp"), parameters);
  EXPECT_EQ(RunIterations("loop"), (std::vector<std::int64_t>{0, 4, 8}));
}

TEST_F(ComputeProblemTest, ParameterDefaultDeclaredAfterItsUseIsApplied) {
  RunProblem(Input("sequence.inp"), Parameters());
  const std::string json = ReadText(temp / "out/results.json");
  EXPECT_TRUE(Contains(json, "\"TestRequired.Value\": 2.5")) << json;
  EXPECT_TRUE(Contains(json, "\"TestRequired.Count\": 7")) << json;
}

TEST_F(ComputeProblemTest, OverrideNamingNoParameterIsAnErrorWithASuggestion) {
  std::map<std::string, std::string> parameters = Parameters();
  parameters["evrey"] = "2";
  const std::string error = ErrorOf(Input("sequence.inp"), parameters);
  EXPECT_TRUE(Contains(error, "sequence.inp")) << error;
  EXPECT_TRUE(Contains(error, "-D evrey names no parameter")) << error;
  EXPECT_TRUE(Contains(error, "did you mean 'every'")) << error;
  EXPECT_TRUE(Events().empty());
}

TEST_F(ComputeProblemTest, WritesResultsJsonWithFullPrecisionAndEscapedStrings) {
  RunProblem(Input("sequence.inp"), Parameters());
  const std::string json = ReadText(temp / "out/results.json");
  EXPECT_TRUE(Contains(json, "\"answer\": 42")) << json;
  EXPECT_TRUE(Contains(json, "\"sum\": 0.30000000000000004")) << json;
  EXPECT_TRUE(Contains(json, "\"tiny\": 1.25e-300")) << json;
  EXPECT_TRUE(Contains(json, "\"label\": \"he said \\\"hi\\\"\\\\\\n\"")) << json;
  EXPECT_TRUE(Contains(json, "\"iterations\": 10")) << json;
  EXPECT_TRUE(Contains(json, "\"time\": 5")) << json;
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(json.substr(json.size() - 2), "}\n");
  // Keys sorted, no temporary left behind.
  EXPECT_LT(json.find("\"answer\""), json.find("\"sum\""));
  EXPECT_FALSE(fs::exists(temp / "out/results.json.tmp"));
}

TEST_F(ComputeProblemTest, PrintsResultsUnlessQuiet) {
  DEM::ComputeProblem::Options options;
  options.parameters = Parameters();
  options.quiet = false;
  DEM::ComputeProblem problem(Input("sequence.inp"), options);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  problem.Execute();
  const std::string out = ::testing::internal::GetCapturedStdout();
  ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(Contains(out, "answer = 42\n")) << out;
  EXPECT_TRUE(Contains(out, "label = he said \"hi\"")) << out;
  EXPECT_TRUE(Contains(out, "sum = 0.30000000000000004\n")) << out;
  EXPECT_EQ(problem.Results().at("answer"), "42");
  EXPECT_EQ(problem.OutDir(), temp / "out");
  EXPECT_EQ(problem.OutputPath("x.gdd"), temp / "out/x.gdd");
  EXPECT_EQ(problem.TotalIterations(), 10);

  ResetRecords();
  ::testing::internal::CaptureStdout();
  RunProblem(Input("sequence.inp"), Parameters());
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
}

TEST_F(ComputeProblemTest, TimeStepMayComeFromAPreProcessingPlugin) {
  RunProblem(Input("time_step_from_plugin.inp"), Parameters());
  EXPECT_EQ(RunIterations("each"), (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(Events().back().time, 4 * 0.125);
  EXPECT_DOUBLE_EQ(Events().back().timeStep, 0.125);
}

TEST_F(ComputeProblemTest, NoTimeStepAfterPreProcessingIsAnErrorAtComputeProblem) {
  const std::string error = ErrorOf(Input("missing_time_step.inp"), Parameters());
  EXPECT_TRUE(Contains(error, "missing_time_step.inp:5: <ComputeProblem> attribute 'TimeStep'"))
      << error;
  EXPECT_TRUE(Contains(error, "time step")) << error;
  EXPECT_TRUE(RunIterations("each").empty());
}

TEST_F(ComputeProblemTest, ReadsMathFunctionsLoadsAndBoundaryConditions) {
  DEM::ComputeProblem::Options options;
  options.parameters = Parameters();
  options.quiet = true;
  DEM::ComputeProblem problem(Input("loads.inp"), options);
  problem.Execute();

  ASSERT_EQ(problem.Loads().size(), 1u);
  const DEM::LoadInput& load = problem.Loads()[0];
  EXPECT_EQ(load.id, "Pull");
  EXPECT_EQ(load.setId, "Cylinder-xMax");
  ASSERT_NE(load.totalForce[0].function, nullptr);
  EXPECT_EQ(load.totalForce[0].function, &problem.Function("Ramp"));
  EXPECT_EQ(load.totalForce[1].function, nullptr);
  EXPECT_DOUBLE_EQ(load.totalForce[2].constant, -1.5);

  ASSERT_EQ(problem.BoundaryConditions().size(), 3u);
  const DEM::BoundaryConditionInput& fix = problem.BoundaryConditions()[0];
  EXPECT_EQ(fix.id, "Fix");
  EXPECT_EQ(fix.setId, "xMin"); // given with the DiscreteElementSet alias
  ASSERT_TRUE(fix.quaternion.has_value());
  EXPECT_DOUBLE_EQ((*fix.quaternion)[3].constant, 1.0);
  EXPECT_FALSE(fix.rotationVector.has_value());
  const DEM::BoundaryConditionInput& twist = problem.BoundaryConditions()[1];
  EXPECT_EQ(twist.setId, "Global");
  EXPECT_FALSE(twist.quaternion.has_value());
  ASSERT_TRUE(twist.rotationVector.has_value());
  EXPECT_NE((*twist.rotationVector)[0].function, nullptr);
  EXPECT_EQ(fix.prescribedAxes, 7);
  EXPECT_EQ(problem.BoundaryConditions()[2].prescribedAxes, 1); // Free="yZ": X imposed only

  // RampAndConstant Limit=4 Constant=8 on the iteration: 2 n up to 4, then 8.
  ASSERT_EQ(Probes().size(), 6u);
  const double expected[] = {0., 2., 4., 6., 8., 8.};
  for (std::size_t n = 0; n < 6; ++n) {
    EXPECT_EQ(Probes()[n].iteration, static_cast<std::int64_t>(n));
    EXPECT_DOUBLE_EQ(Probes()[n].force.x(), expected[n]);
    EXPECT_DOUBLE_EQ(Probes()[n].force.z(), -1.5);
    EXPECT_DOUBLE_EQ(Probes()[n].displacement.y(), expected[n]);
  }
  EXPECT_THROW(problem.Function("Rmap"), Util::Error);
  try {
    problem.Function("Rmap");
  } catch (const Util::Error& error) {
    EXPECT_TRUE(Contains(error.what(), "did you mean 'Ramp'")) << error.what();
  }
  EXPECT_EQ(problem.Domain().ElementCount(), 4u);
}

TEST_F(ComputeProblemTest, SampleIsRelativeToTheInputAndOutDirToTheCurrentDirectory) {
  fs::create_directories(temp.Path() / "case");
  fs::copy_file(Input("relative_sample.inp"), temp / "case/relative_sample.inp");
  WriteSample(temp / "case/sample.gdd");
  fs::create_directories(temp.Path() / "work");
  const WorkingDirectory work(temp.Path() / "work");
  DEM::ComputeProblem::Options options;
  options.quiet = true;
  DEM::ComputeProblem problem("../case/relative_sample.inp", options);
  EXPECT_NO_THROW(problem.Execute());
  EXPECT_TRUE(fs::exists(temp.Path() / "work/Results/results.json"));
  EXPECT_FALSE(fs::exists(temp.Path() / "case/Results"));
  EXPECT_EQ(problem.Domain().ElementCount(), 4u);
  EXPECT_EQ(fs::path(problem.SampleFile()).filename(), "sample.gdd");
}

TEST_F(ComputeProblemTest, PluginFailureNamesThePluginItsLineAndTheIteration) {
  const std::string error = ErrorOf(Input("plugin_throws.inp"), Parameters());
  EXPECT_TRUE(Contains(error, "plugin_throws.inp:7: <PlugIn> plugin 'TestThrow' failed at "
                              "iteration 2: boom"))
      << error;
  EXPECT_EQ(RunIterations("each"), (std::vector<std::int64_t>{0, 1, 2}));
}

// ---------------------------------------------------------------- Run::Main(argc, argv)

int CallRun(std::vector<std::string> arguments, std::string* out = nullptr,
            std::string* err = nullptr) {
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int code = Run::Main(static_cast<int>(arguments.size()), argv.data());
  const std::string capturedOut = ::testing::internal::GetCapturedStdout();
  const std::string capturedErr = ::testing::internal::GetCapturedStderr();
  if (out) *out = capturedOut;
  if (err) *err = capturedErr;
  return code;
}

TEST_F(ComputeProblemTest, RunParsesParametersThreadsAndQuiet) {
  std::string out;
  EXPECT_EQ(CallRun({"granoo", Input("sequence.inp"), "-D", "out=" + (temp / "out"),
                     "-Dsample=" + (temp / "sample.gdd"), "-D", "every=5", "--threads", "2",
                     "--quiet"},
                    &out),
            0);
  EXPECT_EQ(out, "");
  EXPECT_EQ(RunIterations("loop"), (std::vector<std::int64_t>{0, 5}));
  EXPECT_TRUE(fs::exists(temp / "out/results.json"));
}

TEST_F(ComputeProblemTest, RunReportsErrorsOnStderrWithExitCode1) {
  std::string err;
  EXPECT_EQ(CallRun({"granoo", Input("unknown_plugin.inp"), "-Dout=" + (temp / "out"),
                     "-Dsample=" + (temp / "sample.gdd")},
                    nullptr, &err),
            1);
  EXPECT_EQ(err.rfind("granoo: error: ", 0), 0u) << err;
  EXPECT_TRUE(Contains(err, "unknown_plugin.inp:7:")) << err;

  EXPECT_EQ(CallRun({"granoo"}, nullptr, &err), 1);
  EXPECT_TRUE(Contains(err, "granoo: error: no input file given")) << err;
  EXPECT_EQ(CallRun({"granoo", "a.inp", "--bogus"}, nullptr, &err), 1);
  EXPECT_TRUE(Contains(err, "unknown option '--bogus'")) << err;
  EXPECT_EQ(CallRun({"granoo", "a.inp", "--threads", "zero"}, nullptr, &err), 1);
  EXPECT_TRUE(Contains(err, "--threads")) << err;
  EXPECT_EQ(CallRun({"granoo", "a.inp", "-D", "novalue"}, nullptr, &err), 1);
  EXPECT_TRUE(Contains(err, "'novalue' is not a parameter assignment")) << err;
  EXPECT_EQ(CallRun({"granoo", "a.inp", "b.inp"}, nullptr, &err), 1);
  EXPECT_TRUE(Contains(err, "unexpected argument 'b.inp' (after 'a.inp')")) << err;
  EXPECT_EQ(CallRun({"granoo", temp / "nowhere.inp"}, nullptr, &err), 1);
  EXPECT_TRUE(Contains(err, "nowhere.inp")) << err;
}

// A plugin that cannot be checkpointed makes a checkpointed run (or a restart) fail before it
// starts, naming the plugin, its line and its reason; without checkpoints the run goes on.
TEST_F(ComputeProblemTest, CheckpointingAPluginThatCannotBeIsRefusedUpFront) {
  std::string err;
  const std::string out = "-Dout=" + (temp / "out"), sample = "-Dsample=" + (temp / "sample.gdd");
  EXPECT_EQ(CallRun({"granoo", Input("uncheckpointable.inp"), out, sample, "--quiet",
                     "--checkpoint-every", "2"},
                    nullptr, &err),
            1);
  EXPECT_TRUE(Contains(err, "uncheckpointable.inp:7: <PlugIn> plugin 'TestUncheckpointable' "
                            "cannot be checkpointed: it keeps a secret"))
      << err;
  EXPECT_FALSE(fs::exists(temp / "out"));
  EXPECT_EQ(CallRun({"granoo", Input("uncheckpointable.inp"), out, sample, "--quiet"}), 0);
}

TEST_F(ComputeProblemTest, RunHelpPrintsUsage) {
  std::string out;
  EXPECT_EQ(CallRun({"granoo", "--help"}, &out), 0);
  EXPECT_TRUE(Contains(out, "usage: granoo FILE.inp")) << out;
  EXPECT_TRUE(Contains(out, "-D name=value")) << out;
  EXPECT_TRUE(Contains(out, "--threads N")) << out;
}

} // namespace

namespace {

struct Counter {
  int value = 0;
};

std::string WriteEmptyInput(const TempDir& temp, const std::string& name, long iterations) {
  const std::string path = temp / name;
  std::ofstream(path) << "<GranOO><ComputeProblem TotIteration=\"" << iterations
                      << "\" OutDir=\"" << (temp / "out") << "\"/></GranOO>\n";
  return path;
}

} // namespace

// A service is one default-constructed object per problem, the same on every call.
TEST(ComputeProblemService, OnePerProblemMadeOnFirstUse) {
  TempDir temp;
  const std::string input = WriteEmptyInput(temp, "empty.inp", 0);
  DEM::ComputeProblem first(input, {}), second(input, {});
  EXPECT_EQ(first.Service<Counter>().value, 0);
  first.Service<Counter>().value = 7;
  EXPECT_EQ(first.Service<Counter>().value, 7);
  EXPECT_EQ(&first.Service<Counter>(), &first.Service<Counter>());
  EXPECT_EQ(second.Service<Counter>().value, 0); // no state shared between problems
  EXPECT_EQ(first.Service<std::string>(), "");  // one slot per type
}

#ifdef _OPENMP
// Options::threads holds during Execute only: the caller's OpenMP setting comes back, also
// after a failed run.
TEST(ComputeProblemThreads, CallersThreadCountIsRestored) {
  TempDir temp;
  const int before = omp_get_max_threads();
  omp_set_num_threads(3);
  DEM::ComputeProblem::Options options;
  options.threads = 1;
  options.quiet = true;
  DEM::ComputeProblem(WriteEmptyInput(temp, "ok.inp", 0), options).Execute();
  EXPECT_EQ(omp_get_max_threads(), 3);
  // TotIteration > 0 with no time step: an error after the thread count was set.
  EXPECT_THROW(DEM::ComputeProblem(WriteEmptyInput(temp, "bad.inp", 5), options).Execute(),
               Util::Error);
  EXPECT_EQ(omp_get_max_threads(), 3);
  omp_set_num_threads(before);
}
#endif
