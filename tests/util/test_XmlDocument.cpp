#include "GranOO/Util/XmlDocument.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using Util::Error;
using Util::XmlDocument;
using Util::XmlElement;

namespace {

const std::string dataDir = GRANOO_UTIL_TEST_DATA_DIR;

// Runs action, which must throw Util::Error, and returns the error for inspection.
Error Caught(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error;
  }
  ADD_FAILURE() << "no Util::Error was thrown";
  return Error("nothing thrown");
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Line numbers in these in-memory documents: the text starts on line 1 right after R"(.
XmlDocument Doc(const std::string& text, XmlDocument::Overrides overrides = {}) {
  return XmlDocument::LoadString(text, "test.inp", std::move(overrides));
}

} // namespace

// ---- loading errors -----------------------------------------------------------------------

TEST(XmlDocument, MissingFileNamesTheFileAndSuggestsAFix) {
  const std::string path = dataDir + "/no_such_input.inp";
  const Error error = Caught([&] { XmlDocument::Load(path); });
  EXPECT_EQ(error.Where().file, path);
  EXPECT_TRUE(Contains(error.what(), "not found")) << error.what();
  EXPECT_TRUE(Contains(error.Hint(), "current directory")) << error.Hint();
}

TEST(XmlDocument, DirectoryIsNotAnInputFile) {
  const Error error = Caught([&] { XmlDocument::Load(dataDir); });
  EXPECT_TRUE(Contains(error.what(), "directory")) << error.what();
}

TEST(XmlDocument, UnclosedTagReportsTheLineTinyXmlGives) {
  // data/unclosed_tag.inp: <PlugIn Id="Check3D"> on line 5 is never closed.
  const std::string path = dataDir + "/unclosed_tag.inp";
  const Error error = Caught([&] { XmlDocument::Load(path); });
  EXPECT_EQ(error.Where().file, path);
  EXPECT_EQ(error.Where().line, 5);
  EXPECT_TRUE(Contains(error.what(), path + ":5:")) << error.what();
  EXPECT_TRUE(Contains(error.Hint(), "XML_ERROR_MISMATCHED_ELEMENT")) << error.Hint();
}

TEST(XmlDocument, ThesisB8TagEndedBySlashOnlyIsReportedOnItsLine) {
  // data/thesis_b8_defect.inp reproduces a defect of the thesis's Appendix B.8: the
  // ConvertBondToBeam3D tag opened on line 6 ends with "/" instead of "/>" on line 7. tinyxml2
  // reports the line where the faulty tag starts.
  const Error error = Caught([&] { XmlDocument::Load(dataDir + "/thesis_b8_defect.inp"); });
  EXPECT_EQ(error.Where().line, 6);
  EXPECT_TRUE(Contains(error.Hint(), "tinyxml2")) << error.Hint();
}

TEST(XmlDocument, EmptyDocumentAndSecondRootAreErrors) {
  EXPECT_THROW(Doc(""), Error);
  const Error error = Caught([] { Doc("<GranOO/>\n<Other/>\n"); });
  EXPECT_EQ(error.Where().line, 2);
  EXPECT_EQ(error.Where().element, "Other");
}

// ---- attribute errors ---------------------------------------------------------------------

TEST(XmlDocument, UnparsableNumberNamesFileLineElementAttributeAndText) {
  // data/bad_number.inp: the <PlugIn> starts on line 6, YoungModulus="1.e9x" is on line 7.
  const std::string path = dataDir + "/bad_number.inp";
  const XmlDocument doc = XmlDocument::Load(path);
  const XmlElement plugin = doc.Root().RequiredChild("PreProcessing").RequiredChild("PlugIn");
  EXPECT_EQ(plugin.Line(), 6);
  const Error error = Caught([&] { plugin.Get<double>("YoungModulus"); });
  EXPECT_EQ(error.Where().file, path);
  EXPECT_EQ(error.Where().line, 7);
  EXPECT_EQ(error.Where().element, "PlugIn");
  EXPECT_EQ(error.Where().attribute, "YoungModulus");
  EXPECT_EQ(error.Message(), "'1.e9x' is not a number");
  EXPECT_TRUE(Contains(error.what(), path + ":7: <PlugIn> attribute 'YoungModulus'"))
      << error.what();
  EXPECT_DOUBLE_EQ(plugin.Get<double>("RadiusRatio"), 0.6); // the other attributes still read
}

TEST(XmlDocument, UndeclaredAttributeSuggestsTheClosestDeclaredName) {
  const XmlDocument doc = Doc(R"(<GranOO>
  <PlugIn Id="ConvertBondToBeam3D"
          YoungModulu="10e9" RadiusRatio="0.6"/>
</GranOO>)");
  const XmlElement plugin = doc.Root().RequiredChild("PlugIn");
  const std::vector<std::string> declared{"Id",          "Bond3DSet",    "YoungModulus",
                                          "RadiusRatio", "PoissonRatio", "FailureStress"};
  const Error error = Caught([&] { plugin.CheckAttributes(declared); });
  EXPECT_EQ(error.Where().attribute, "YoungModulu");
  EXPECT_EQ(error.Where().line, 3);
  EXPECT_TRUE(Contains(error.what(), "did you mean 'YoungModulus'?")) << error.what();
  EXPECT_NO_THROW(plugin.CheckAttributes({"Id", "YoungModulu", "RadiusRatio"}));
}

TEST(XmlDocument, MissingRequiredAttributeNamesElementAndAttribute) {
  const XmlDocument doc = Doc(R"(<GranOO>
  <PreProcessing>
    <PlugIn Id="ComputeOptimalTimeStep3D"/>
  </PreProcessing>
</GranOO>)");
  const XmlElement plugin = doc.Root().RequiredChild("PreProcessing").RequiredChild("PlugIn");
  const Error error = Caught([&] { plugin.Get<double>("Ratio"); });
  EXPECT_EQ(error.Where().file, "test.inp");
  EXPECT_EQ(error.Where().line, 3);
  EXPECT_EQ(error.Where().element, "PlugIn");
  EXPECT_EQ(error.Where().attribute, "Ratio");
  EXPECT_TRUE(Contains(error.what(), "missing")) << error.what();
  EXPECT_DOUBLE_EQ(plugin.Get("Ratio", 0.14), 0.14); // the optional form takes the default
}

TEST(XmlDocument, MissingRequiredChildNamesTheParentAndItsLine) {
  const XmlDocument doc = Doc("<GranOO>\n  <Processing>\n  </Processing>\n</GranOO>\n");
  const XmlElement processing = doc.Root().RequiredChild("Processing");
  const Error error = Caught([&] { processing.RequiredChild("PlugIn"); });
  EXPECT_EQ(error.Where().element, "Processing");
  EXPECT_EQ(error.Where().line, 2);
  EXPECT_TRUE(Contains(error.what(), "<PlugIn>")) << error.what();
  EXPECT_FALSE(processing.FirstChild("PlugIn").has_value());
}

TEST(XmlDocument, UnknownChildElementSuggestsTheClosest) {
  const XmlDocument doc = Doc("<GranOO>\n  <Procesing/>\n</GranOO>\n");
  const Error error = Caught([&] {
    doc.Root().CheckChildren({"PreProcessing", "Processing", "PostProcessing"});
  });
  EXPECT_EQ(error.Where().line, 2);
  EXPECT_TRUE(Contains(error.what(), "did you mean 'Processing'")) << error.what();
}

// ---- parameters ---------------------------------------------------------------------------

TEST(XmlDocument, FileDefaultsAreSubstitutedIncludingInsideText) {
  const XmlDocument doc = XmlDocument::Load(dataDir + "/parameters.inp", {{"Radius", "0.6"}});
  const XmlElement problem = doc.Root().RequiredChild("ComputeProblem");
  EXPECT_EQ(problem.Get<long>("TotIteration"), 10000L);
  EXPECT_EQ(problem.Get<std::string>("OutDir"), "Results/tension");
  EXPECT_EQ(problem.RawAttribute("OutDir").value(), "${Dir}/tension");
}

TEST(XmlDocument, OverrideBeatsTheFileDefault) {
  const XmlDocument doc =
      XmlDocument::Load(dataDir + "/parameters.inp", {{"Young", "2.695e11"}, {"Radius", "0.68"}});
  const XmlElement plugin = doc.Root().RequiredChild("PreProcessing").RequiredChild("PlugIn");
  EXPECT_DOUBLE_EQ(plugin.Get<double>("YoungModulus"), 2.695e11); // -D value, not 10e9
  EXPECT_DOUBLE_EQ(plugin.Get<double>("RadiusRatio"), 0.68);
  EXPECT_EQ(doc.Parameters().at("Young"), "2.695e11");
  EXPECT_EQ(doc.Parameters().at("Dir"), "Results");
}

TEST(XmlDocument, UndefinedParameterNamesEverythingAndListsTheKnownOnes) {
  // parameters.inp line 8 uses ${Radius}, which it does not declare.
  const std::string path = dataDir + "/parameters.inp";
  const XmlDocument doc = XmlDocument::Load(path);
  const XmlElement plugin = doc.Root().RequiredChild("PreProcessing").RequiredChild("PlugIn");
  const Error error = Caught([&] { plugin.Get<double>("RadiusRatio"); });
  EXPECT_EQ(error.Where().file, path);
  EXPECT_EQ(error.Where().line, 8);
  EXPECT_EQ(error.Where().element, "PlugIn");
  EXPECT_EQ(error.Where().attribute, "RadiusRatio");
  EXPECT_TRUE(Contains(error.Message(), "${Radius}")) << error.what();
  EXPECT_TRUE(Contains(error.Hint(), "'Dir', 'Iterations', 'Young'")) << error.Hint();
  EXPECT_TRUE(Contains(error.Hint(), "-D Radius=value")) << error.Hint();
}

TEST(XmlDocument, UnusedOverridesAreDetected) {
  // Young: declared; Radius: used only; Stray: neither.
  const XmlDocument doc = XmlDocument::Load(dataDir + "/parameters.inp",
                                            {{"Young", "1"}, {"Radius", "0.5"}, {"Stray", "3"}});
  EXPECT_EQ(doc.UnusedOverrides(), std::vector<std::string>{"Stray"});
}

TEST(XmlDocument, ParameterDeclarationErrors) {
  EXPECT_THROW(Doc(R"(<R><Parameter Name="a" Value="1"/><Parameter Name="a" Value="2"/></R>)"),
               Error);                                                            // declared twice
  EXPECT_THROW(Doc(R"(<R><Parameter Name="a"/></R>)"), Error);                    // no Value
  EXPECT_THROW(Doc(R"(<R><Parameter Name="a" Value="1" Unit="m"/></R>)"), Error); // unknown attr
  EXPECT_THROW(Doc("<R/>", {{"bad name", "1"}}), Error);                          // invalid -D name
  const XmlDocument doc = Doc(R"(<R A="${x"/>)");
  EXPECT_THROW(doc.Root().Get<std::string>("A"), Error); // unterminated ${
}

TEST(XmlDocument, ParseOverrideSplitsAtTheFirstEqualSign) {
  EXPECT_EQ(XmlDocument::ParseOverride("Young=1e9"),
            std::make_pair(std::string("Young"), std::string("1e9")));
  EXPECT_EQ(XmlDocument::ParseOverride("Expr=a=b").second, "a=b");
  EXPECT_EQ(XmlDocument::ParseOverride("Empty=").second, "");
  EXPECT_THROW(XmlDocument::ParseOverride("NoValue"), Error);
  EXPECT_THROW(XmlDocument::ParseOverride("=1"), Error);
}

// ---- typed access -------------------------------------------------------------------------

TEST(XmlDocument, TypedAccessForEveryType) {
  const XmlDocument doc = Doc(R"(<T D1="1.e9" D2=" -2.5e-3 " D3="+4" I="-42" L="5000000000"
  B1="yes" B2="no" B3="true" B4="false" B5="1" B6="0" B7="YES" S="Cylinder-xMax"/>)");
  const XmlElement e = doc.Root();
  EXPECT_DOUBLE_EQ(e.Get<double>("D1"), 1.0e9);
  EXPECT_DOUBLE_EQ(e.Get<double>("D2"), -2.5e-3); // surrounding blanks ignored
  EXPECT_DOUBLE_EQ(e.Get<double>("D3"), 4.0);
  EXPECT_EQ(e.Get<int>("I"), -42);
  EXPECT_EQ(e.Get<long>("L"), 5000000000L); // beyond the 32-bit int range
  EXPECT_TRUE(e.Get<bool>("B1"));
  EXPECT_FALSE(e.Get<bool>("B2"));
  EXPECT_TRUE(e.Get<bool>("B3"));
  EXPECT_FALSE(e.Get<bool>("B4"));
  EXPECT_TRUE(e.Get<bool>("B5"));
  EXPECT_FALSE(e.Get<bool>("B6"));
  EXPECT_TRUE(e.Get<bool>("B7"));
  EXPECT_EQ(e.Get<std::string>("S"), "Cylinder-xMax");
}

TEST(XmlDocument, OptionalAccessReturnsDefaultsOnlyWhenAbsent) {
  const XmlDocument doc = Doc(R"(<T Present="7"/>)");
  const XmlElement e = doc.Root();
  EXPECT_EQ(e.Get("Present", 1), 7);
  EXPECT_EQ(e.Get("Absent", 1), 1);
  EXPECT_EQ(e.Get("Absent", 2L), 2L);
  EXPECT_DOUBLE_EQ(e.Get("Absent", 0.5), 0.5);
  EXPECT_TRUE(e.Get("Absent", true));
  EXPECT_EQ(e.Get("Absent", "Results"), "Results");
  EXPECT_EQ(e.Get<std::string>("Absent", "Out"), "Out");
  EXPECT_TRUE(e.Has("Present"));
  EXPECT_FALSE(e.Has("Absent"));
}

TEST(XmlDocument, BadTypedValuesAreRejectedWithTheText) {
  const XmlDocument doc = Doc(R"(<T I="3.0" Big="3000000000" B="maybe" N="nan" H="1e400" E=""/>)");
  const XmlElement e = doc.Root();
  EXPECT_EQ(Caught([&] { e.Get<int>("I"); }).Message(), "'3.0' is not an integer");
  EXPECT_EQ(Caught([&] { e.Get<int>("Big"); }).Message(), "'3000000000' is not an integer");
  EXPECT_EQ(Caught([&] { e.Get<bool>("B"); }).Message(), "'maybe' is not a boolean");
  EXPECT_EQ(Caught([&] { e.Get<double>("N"); }).Message(), "'nan' is not a number");
  EXPECT_EQ(Caught([&] { e.Get<double>("H"); }).Message(), "'1e400' is not a number");
  EXPECT_EQ(Caught([&] { e.Get<double>("E"); }).Message(), "'' is not a number");
  EXPECT_EQ(Caught([&] { e.Get("I", 0); }).Message(), "'3.0' is not an integer"); // optional too
}

// ---- navigation ---------------------------------------------------------------------------

TEST(XmlDocument, NavigatesTheReconstructedThesisTensionInput) {
  // data/tension.inp is the thesis's Tension.inp (Appendix B.8) made well-formed, copied verbatim.
  const std::string path = dataDir + "/tension.inp";
  const XmlDocument doc = XmlDocument::Load(path);
  const XmlElement root = doc.Root();
  EXPECT_EQ(root.Name(), "GranOO");
  EXPECT_EQ(root.File(), path);
  EXPECT_EQ(doc.File(), path);
  EXPECT_EQ(root.Line(), 2);
  EXPECT_EQ(root.Children().size(), 8u); // ComputeProblem ... BoundaryCondition
  const std::vector<XmlElement> processing = root.RequiredChild("Processing").Children("PlugIn");
  ASSERT_EQ(processing.size(), 9u);
  EXPECT_EQ(processing.front().Get<std::string>("Id"), "Check3D");
  EXPECT_EQ(processing[3].Line(), 14);
  EXPECT_TRUE(processing[3].Get<bool>("ComputeDeformationEnergy"));
  EXPECT_EQ(processing[8].Get<int>("IterLoop"), 100);
  EXPECT_EQ(processing[0].AttributeNames(), std::vector<std::string>{"Id"});
  EXPECT_DOUBLE_EQ(
      root.RequiredChild("PreProcessing").Children("PlugIn")[0].Get<double>("FailureStress"),
      100e9);
  EXPECT_TRUE(doc.UnusedOverrides().empty());
}

TEST(XmlDocument, ElementsOutliveTheirDocumentObject) {
  std::vector<XmlElement> children;
  {
    const XmlDocument doc = Doc(R"(<R><A V="1"/><B V="2"/></R>)");
    children = doc.Root().Children();
  }
  ASSERT_EQ(children.size(), 2u);
  EXPECT_EQ(children[1].Name(), "B");
  EXPECT_EQ(children[1].Get<int>("V"), 2);
}
