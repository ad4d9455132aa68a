#pragma once

#include "GranOO/Util/MathFunction.hpp"

#include <memory>

namespace Util {

// f(x) = Offset + Amplitude · sin(2π · Frequency · x + Phase); Frequency in Hz when the variable
// is Time (cycles per iteration when it is Iteration), Phase in rad.
// XML: <Sinusoid Amplitude=".." Frequency=".." [Phase="0"] [Offset="0"] [VariableRef=".."]/>
class SinusoidFunction : public MathFunction {
public:
  SinusoidFunction(double amplitude, double frequency, double phase = 0.0, double offset = 0.0,
                   Variable variable = Variable::Iteration);

  double Value(double x) const override;
  double Amplitude() const { return amplitude_; }
  double Frequency() const { return frequency_; }
  double Phase() const { return phase_; }
  double Offset() const { return offset_; }

  static std::unique_ptr<SinusoidFunction> FromXml(const XmlElement& kindElement);

private:
  double amplitude_;
  double frequency_;
  double phase_;
  double offset_;
};

} // namespace Util
