#include "GranOO/Util/ConstantFunction.hpp"
#include "GranOO/Util/LinearFunction.hpp"
#include "GranOO/Util/MathFunction.hpp"
#include "GranOO/Util/PiecewiseLinearFunction.hpp"
#include "GranOO/Util/RampAndConstant.hpp"
#include "GranOO/Util/SinusoidFunction.hpp"
#include "GranOO/Util/XmlDocument.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using Util::Error;
using Util::MathFunction;
using Variable = Util::MathFunction::Variable;

namespace {

const double pi = 3.14159265358979323846;

Error Caught(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error;
  }
  ADD_FAILURE() << "no Util::Error was thrown";
  return Error("nothing thrown");
}

// Parses text (line 1 = the <MathFunction> line) and reads its root as a MathFunction.
std::unique_ptr<MathFunction> Parse(const std::string& text) {
  const Util::XmlDocument doc = Util::XmlDocument::LoadString(text, "functions.inp");
  return MathFunction::FromXml(doc.Root());
}

} // namespace

TEST(RampAndConstant, ThesisTensionRampValues) {
  // Thesis Appendix B.8: Limit 1000, Constant 1e9. Hand computed: 1e9·0/1000 = 0,
  // 1e9·500/1000 = 5e8, then 1e9 from x = Limit on.
  const Util::RampAndConstant ramp(1000.0, 1.0e9);
  EXPECT_DOUBLE_EQ(ramp.Value(0.0), 0.0);
  EXPECT_DOUBLE_EQ(ramp.Value(500.0), 5.0e8);
  EXPECT_DOUBLE_EQ(ramp.Value(1000.0), 1.0e9);
  EXPECT_DOUBLE_EQ(ramp.Value(2000.0), 1.0e9);
  EXPECT_DOUBLE_EQ(ramp.Value(250.0), 2.5e8);
  EXPECT_EQ(ramp.VariableRef(), Variable::Iteration);
}

TEST(RampAndConstant, LimitMustBePositive) {
  EXPECT_THROW(Util::RampAndConstant(0.0, 1.0), Error);
  EXPECT_THROW(Util::RampAndConstant(-5.0, 1.0), Error);
  EXPECT_THROW(Util::RampAndConstant(std::nan(""), 1.0), Error);
}

TEST(MathFunction, ValueAtReadsTheDeclaredVariable) {
  const Util::LinearFunction byIteration(2.0, 0.0, Variable::Iteration);
  const Util::LinearFunction byTime(2.0, 0.0, Variable::Time);
  EXPECT_DOUBLE_EQ(byIteration.ValueAt(10, 0.5), 20.0); // 2·10
  EXPECT_DOUBLE_EQ(byTime.ValueAt(10, 0.5), 1.0);       // 2·0.5
}

TEST(MathFunction, ConstantLinearAndSinusoid) {
  EXPECT_DOUBLE_EQ(Util::ConstantFunction(3.5).Value(-1e9), 3.5);
  EXPECT_DOUBLE_EQ(Util::LinearFunction(-2.0, 1.0).Value(3.0), -5.0); // -2·3 + 1
  // 2 Hz, amplitude 3, offset 1: a quarter period (0.125 s) is the crest 1 + 3 = 4, half a
  // period (0.25 s) is back to the offset; phase π/2 turns the sine into a cosine at x = 0.
  const Util::SinusoidFunction wave(3.0, 2.0, 0.0, 1.0, Variable::Time);
  EXPECT_NEAR(wave.Value(0.0), 1.0, 1e-15);
  EXPECT_NEAR(wave.Value(0.125), 4.0, 1e-14);
  EXPECT_NEAR(wave.Value(0.25), 1.0, 1e-14);
  EXPECT_NEAR(Util::SinusoidFunction(3.0, 2.0, pi / 2.0).Value(0.0), 3.0, 1e-14);
}

TEST(PiecewiseLinearFunction, InterpolatesAndIsConstantOutside) {
  const Util::PiecewiseLinearFunction table({{0.0, 0.0}, {10.0, 100.0}, {20.0, 50.0}});
  EXPECT_DOUBLE_EQ(table.Value(-5.0), 0.0); // before the table: first y
  EXPECT_DOUBLE_EQ(table.Value(0.0), 0.0);
  EXPECT_DOUBLE_EQ(table.Value(2.5), 25.0);   // 100·2.5/10
  EXPECT_DOUBLE_EQ(table.Value(10.0), 100.0); // on a knot
  EXPECT_DOUBLE_EQ(table.Value(15.0), 75.0);  // halfway from 100 to 50
  EXPECT_DOUBLE_EQ(table.Value(20.0), 50.0);
  EXPECT_DOUBLE_EQ(table.Value(1e6), 50.0); // after the table: last y
}

TEST(PiecewiseLinearFunction, RequiresStrictlyIncreasingX) {
  EXPECT_THROW(Util::PiecewiseLinearFunction({{0.0, 1.0}, {0.0, 2.0}}), Error);
  EXPECT_THROW(Util::PiecewiseLinearFunction({{1.0, 1.0}, {0.0, 2.0}}), Error);
  EXPECT_THROW(Util::PiecewiseLinearFunction({{1.0, 1.0}}), Error);
}

TEST(MathFunctionFromXml, ReadsTheThesisRamp) {
  const auto f = Parse(R"(<MathFunction Id="TensionRamp">
  <RampAndConstant Limit="1000." Constant="1.e9" VariableRef="Iteration"/>
</MathFunction>)");
  EXPECT_EQ(f->Id(), "TensionRamp");
  EXPECT_EQ(f->VariableRef(), Variable::Iteration);
  const auto* ramp = dynamic_cast<const Util::RampAndConstant*>(f.get());
  ASSERT_NE(ramp, nullptr);
  EXPECT_DOUBLE_EQ(ramp->Limit(), 1000.0);
  EXPECT_DOUBLE_EQ(f->Value(500.0), 5.0e8);
}

TEST(MathFunctionFromXml, ReadsEveryKind) {
  EXPECT_DOUBLE_EQ(Parse(R"(<MathFunction Id="c"><Constant Value="7"/></MathFunction>)")->Value(3),
                   7.0);
  const auto line = Parse(R"(<MathFunction Id="l">)"
                          R"(<Linear Slope="2" Intercept="1" VariableRef="Time"/></MathFunction>)");
  EXPECT_DOUBLE_EQ(line->Value(3.0), 7.0); // 2·3 + 1
  EXPECT_EQ(line->VariableRef(), Variable::Time);
  const auto wave = Parse(R"(<MathFunction Id="s">)"
                          R"(<Sinusoid Amplitude="2" Frequency="0.5" Offset="1"/></MathFunction>)");
  EXPECT_NEAR(wave->Value(0.5), 3.0, 1e-14); // sin(2π·0.5·0.5) = 1 -> 1 + 2
  const auto table = Parse(R"(<MathFunction Id="p"><PiecewiseLinear VariableRef="Time">
  <Point X="0" Y="0"/>
  <Point X="1e-3" Y="2"/>
</PiecewiseLinear></MathFunction>)");
  EXPECT_DOUBLE_EQ(table->Value(0.25e-3), 0.5);
  EXPECT_EQ(table->VariableRef(), Variable::Time);
}

TEST(MathFunctionFromXml, UnknownKindSuggestsTheClosest) {
  const Error error = Caught([] {
    Parse(
        "<MathFunction Id=\"f\">\n  <RampAndConstnt Limit=\"1\" Constant=\"2\"/>\n</MathFunction>");
  });
  EXPECT_EQ(error.Where().line, 2);
  EXPECT_EQ(error.Where().element, "RampAndConstnt");
  EXPECT_NE(error.Hint().find("did you mean 'RampAndConstant'?"), std::string::npos)
      << error.Hint();
}

TEST(MathFunctionFromXml, ChecksAttributesAndValues) {
  // Misspelt attribute on the kind element.
  const Error misspelt = Caught([] {
    Parse(R"(<MathFunction Id="f"><RampAndConstant Limit="1" Constnt="2"/></MathFunction>)");
  });
  EXPECT_EQ(misspelt.Where().attribute, "Constnt");
  EXPECT_NE(misspelt.Hint().find("did you mean 'Constant'?"), std::string::npos);
  // Limit <= 0 is reported at the Limit attribute.
  const Error limit = Caught([] {
    Parse(R"(<MathFunction Id="f"><RampAndConstant Limit="0" Constant="2"/></MathFunction>)");
  });
  EXPECT_EQ(limit.Where().attribute, "Limit");
  EXPECT_EQ(limit.Where().file, "functions.inp");
  // Unknown attribute on MathFunction itself, bad VariableRef, missing Id.
  EXPECT_THROW(Parse(R"(<MathFunction Id="f" Kind="x"><Constant Value="1"/></MathFunction>)"),
               Error);
  const Error variable = Caught([] {
    Parse(R"(<MathFunction Id="f"><Constant Value="1" VariableRef="Tme"/></MathFunction>)");
  });
  EXPECT_NE(variable.Hint().find("did you mean 'Time'?"), std::string::npos) << variable.Hint();
  EXPECT_THROW(Parse(R"(<MathFunction><Constant Value="1"/></MathFunction>)"), Error);
}

TEST(MathFunctionFromXml, NeedsExactlyOneKindElement) {
  EXPECT_THROW(Parse(R"(<MathFunction Id="f"/>)"), Error);
  const Error two = Caught([] {
    Parse("<MathFunction Id=\"f\">\n<Constant Value=\"1\"/>\n<Constant "
          "Value=\"2\"/>\n</MathFunction>");
  });
  EXPECT_EQ(two.Where().line, 3);
}

TEST(MathFunctionFromXml, PiecewiseLinearPointsOutOfOrderReportThePointLine) {
  const Error error = Caught([] {
    Parse(R"(<MathFunction Id="p"><PiecewiseLinear>
  <Point X="0" Y="0"/>
  <Point X="2" Y="1"/>
  <Point X="1" Y="3"/>
</PiecewiseLinear></MathFunction>)");
  });
  EXPECT_EQ(error.Where().line, 4);
  EXPECT_EQ(error.Where().element, "Point");
  EXPECT_EQ(error.Where().attribute, "X");
  // A single point, then a misspelt <Point>.
  EXPECT_THROW(Parse(R"(<MathFunction Id="p"><PiecewiseLinear>)"
                     R"(<Point X="0" Y="0"/></PiecewiseLinear></MathFunction>)"),
               Error);
  EXPECT_THROW(Parse(R"(<MathFunction Id="p"><PiecewiseLinear>)"
                     R"(<Pont X="0" Y="0"/><Point X="1" Y="0"/></PiecewiseLinear></MathFunction>)"),
               Error);
}

TEST(MathFunctionFromXml, ReadsTheTensionInputFunction) {
  const Util::XmlDocument doc =
      Util::XmlDocument::Load(std::string(GRANOO_UTIL_TEST_DATA_DIR) + "/tension.inp");
  const auto f = MathFunction::FromXml(doc.Root().RequiredChild("MathFunction"));
  EXPECT_EQ(f->Id(), "TensionRamp");
  EXPECT_DOUBLE_EQ(f->ValueAt(2000, 0.0), 1.0e9);
}
