// Input errors of DEM::ComputeProblem: each one stops the run before anything is simulated,
// with a message naming the file, the line and the item (and a suggestion where one fits).
#include "ComputeProblemSupport.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace ComputeProblemTest;

class InputErrors : public ::testing::Test {
protected:
  void SetUp() override {
    ResetRecords();
    WriteSample(temp / "sample.gdd");
  }
  // The error message of fixture `name`, run with the temporary sample and output directory
  // (each passed only when the fixture uses it: a -D naming no parameter is an error itself).
  std::string ErrorFor(const std::string& name, std::map<std::string, std::string> extra = {}) {
    const std::string text = ReadText(Input(name));
    std::map<std::string, std::string> parameters;
    if (text.find("${out}") != std::string::npos) parameters["out"] = temp / "out";
    if (text.find("${sample}") != std::string::npos) parameters["sample"] = temp / "sample.gdd";
    for (const auto& [key, value] : extra) parameters[key] = value;
    const std::string error = ErrorOf(Input(name), parameters);
    // Validation happens before anything runs: no plugin called, no output directory.
    EXPECT_TRUE(Events().empty()) << name;
    EXPECT_FALSE(fs::exists(temp / "out")) << name;
    return error;
  }
  TempDir temp;
};

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE((text).find(part), std::string::npos) << "expected \"" << (part) << "\" in:\n" << (text)

TEST_F(InputErrors, MalformedXmlNamesTheLineOfTheUnclosedTag) {
  // malformed.inp: <PlugIn Id="TestRecorder"> on line 5 is never closed.
  const std::string error = ErrorFor("malformed.inp");
  EXPECT_CONTAINS(error, "malformed.inp:5:");
  EXPECT_CONTAINS(error, "not closed");
}

TEST_F(InputErrors, UnknownPluginSuggestsTheClosestName) {
  const std::string error = ErrorFor("unknown_plugin.inp");
  EXPECT_CONTAINS(error, "unknown_plugin.inp:7: <PlugIn> attribute 'Id': unknown plugin 'ApplyLoda'");
  EXPECT_CONTAINS(error, "did you mean 'ApplyLoad'");
}

TEST_F(InputErrors, UnknownAttributeSuggestsTheDeclaredName) {
  // The misspelt attribute is on the continuation line 7 of the element opened on line 6.
  const std::string error = ErrorFor("unknown_attribute.inp");
  EXPECT_CONTAINS(error, "unknown_attribute.inp:7: <PlugIn> attribute 'Cuont': unknown attribute");
  EXPECT_CONTAINS(error, "did you mean 'Count'");
}

TEST_F(InputErrors, MissingRequiredAttributeIsNamed) {
  const std::string error = ErrorFor("missing_required.inp");
  EXPECT_CONTAINS(error, "missing_required.inp:7: <PlugIn> attribute 'Value':");
  EXPECT_CONTAINS(error, "required attribute of plugin 'TestRequired' is missing");
  EXPECT_CONTAINS(error, "double in Pa");
}

TEST_F(InputErrors, UnparsableNumberInAPluginAttribute) {
  const std::string error = ErrorFor("bad_number.inp");
  EXPECT_CONTAINS(error, "bad_number.inp:6: <PlugIn> attribute 'Value': '1.e9x' is not a number");
}

TEST_F(InputErrors, UnparsableTimeStepOnItsContinuationLine) {
  const std::string error = ErrorFor("bad_time_step.inp");
  EXPECT_CONTAINS(error,
                  "bad_time_step.inp:4: <ComputeProblem> attribute 'TimeStep': '1e-3s' is not a number");
}

TEST_F(InputErrors, UndefinedParameterListsTheKnownOnes) {
  const std::string error = ErrorFor("undefined_parameter.inp");
  EXPECT_CONTAINS(error, "undefined_parameter.inp:7: <PlugIn> attribute 'Value':");
  EXPECT_CONTAINS(error, "yuong");
  EXPECT_CONTAINS(error, "young");
}

TEST_F(InputErrors, UndefinedParameterWithoutItsOverride) {
  // unknown_set.inp uses ${sample} without declaring a default: without -D it fails at its line.
  std::map<std::string, std::string> parameters{{"out", temp / "out"}};
  const std::string error = ErrorOf(Input("unknown_set.inp"), parameters);
  EXPECT_CONTAINS(error, "unknown_set.inp:4: <SampleFile> attribute 'File':");
  EXPECT_CONTAINS(error, "sample");
}

TEST_F(InputErrors, MissingSampleFileNamesTheFileAndTheLine) {
  const std::string error = ErrorFor("missing_sample.inp");
  EXPECT_CONTAINS(error, "missing_sample.inp:4: <SampleFile> attribute 'File':");
  EXPECT_CONTAINS(error, "does_not_exist.gdd' not found");
  EXPECT_CONTAINS(error, "directory of the input file");
}

TEST_F(InputErrors, CorruptedSampleFileNamesTheFileAndTheLine) {
  const std::string garbage = temp / "garbage.gdd";
  {
    std::ofstream out(garbage, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>((i * 7919 + 13) % 256));
  }
  const std::string error = ErrorFor("corrupted_sample.inp", {{"sample", garbage}});
  EXPECT_CONTAINS(error, "corrupted_sample.inp:5: <SampleFile> attribute 'File':");
  EXPECT_CONTAINS(error, "cannot load sample file '" + garbage + "'");
}

TEST_F(InputErrors, EmptySampleFileIsCorruptedToo) {
  const std::string empty = temp / "empty.gdd";
  std::ofstream(empty).close();
  const std::string error = ErrorFor("corrupted_sample.inp", {{"sample", empty}});
  EXPECT_CONTAINS(error, "corrupted_sample.inp:5:");
  EXPECT_CONTAINS(error, "empty.gdd");
}

TEST_F(InputErrors, UnknownSetIdNamesTheLineAndSuggests) {
  const std::string error = ErrorFor("unknown_set.inp");
  EXPECT_CONTAINS(error,
                  "unknown_set.inp:5: <Load> attribute 'DiscreteElement3DSetId': no element set "
                  "'Cylinder-xMaxx'");
  EXPECT_CONTAINS(error, "did you mean 'xMax'");
  EXPECT_CONTAINS(error, "'Global'");
}

TEST_F(InputErrors, UnknownMathFunctionInAVectorSuggestsTheDefinedOne) {
  const std::string error = ErrorFor("unknown_function.inp");
  EXPECT_CONTAINS(error, "unknown_function.inp:10: <Vector3D> attribute 'X': 'TensionRmap' is "
                         "neither a number nor the Id of a <MathFunction>");
  EXPECT_CONTAINS(error, "did you mean 'TensionRamp'");
}

TEST_F(InputErrors, UnknownElementSuggestsTheTag) {
  const std::string error = ErrorFor("unknown_element.inp");
  EXPECT_CONTAINS(error, "unknown_element.inp:3: <ComputeProblme> unknown element <ComputeProblme>");
  EXPECT_CONTAINS(error, "did you mean 'ComputeProblem'");
}

TEST_F(InputErrors, WrongRootElement) {
  const std::string error = ErrorFor("wrong_root.inp");
  EXPECT_CONTAINS(error, "wrong_root.inp:2: <Granoo> the root element is <Granoo>, not <GranOO>");
}

TEST_F(InputErrors, IterLoopOutsideProcessing) {
  const std::string error = ErrorFor("iterloop_in_preprocessing.inp");
  EXPECT_CONTAINS(error, "iterloop_in_preprocessing.inp:5: <PlugIn> attribute 'IterLoop':");
  EXPECT_CONTAINS(error, "only applies to the plugins of <Processing>");
}

TEST_F(InputErrors, IterLoopMustBePositive) {
  const std::string error = ErrorFor("bad_iterloop.inp");
  EXPECT_CONTAINS(error, "bad_iterloop.inp:5: <PlugIn> attribute 'IterLoop': IterLoop must be at least 1");
}

TEST_F(InputErrors, SetIdAndItsAliasTogether) {
  const std::string error = ErrorFor("both_set_attributes.inp");
  EXPECT_CONTAINS(error, "both_set_attributes.inp:5: <BoundaryCondition> attribute 'DiscreteElementSet':");
  EXPECT_CONTAINS(error, "both DiscreteElement3DSetId and DiscreteElementSet");
}

TEST_F(InputErrors, FreeComponentsAreAxes) {
  const std::string error = ErrorFor("free_unknown_axis.inp");
  EXPECT_CONTAINS(error, "free_unknown_axis.inp:6: <Displacement> attribute 'Free':");
  EXPECT_CONTAINS(error, "names 'W', not an axis");
}

TEST_F(InputErrors, SecondComputeProblem) {
  const std::string error = ErrorFor("duplicate_compute_problem.inp");
  EXPECT_CONTAINS(error, "duplicate_compute_problem.inp:4: <ComputeProblem> a second <ComputeProblem>");
  EXPECT_CONTAINS(error, "line 3");
}

TEST_F(InputErrors, ThesisLoadWithoutTotalForce) {
  // Thesis Appendix B.8 lacks the <TotalForce> opening tag; the <Vector3D> is then misplaced.
  const std::string error = ErrorFor("missing_total_force.inp");
  EXPECT_CONTAINS(error, "missing_total_force.inp:6: <Vector3D> unknown element <Vector3D> inside <Load>");
  EXPECT_CONTAINS(error, "'TotalForce'");
}

TEST_F(InputErrors, MissingInputFile) {
  const std::string missing = temp / "nowhere.inp";
  const std::string error = ErrorOf(missing, {});
  EXPECT_CONTAINS(error, missing + ": input file not found");
}

} // namespace
