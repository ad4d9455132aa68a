#include "GranOO/Util/SinusoidFunction.hpp"

#include "GranOO/Util/XmlElement.hpp"

#include <cmath>

namespace Util {

SinusoidFunction::SinusoidFunction(double amplitude, double frequency, double phase, double offset,
                                   Variable variable)
    : MathFunction(variable), amplitude_(amplitude), frequency_(frequency), phase_(phase),
      offset_(offset) {}

double SinusoidFunction::Value(double x) const {
  constexpr double twoPi = 6.283185307179586476925;
  return offset_ + amplitude_ * std::sin(twoPi * frequency_ * x + phase_);
}

std::unique_ptr<SinusoidFunction> SinusoidFunction::FromXml(const XmlElement& kindElement) {
  kindElement.CheckAttributes({"Amplitude", "Frequency", "Phase", "Offset", "VariableRef"});
  return std::make_unique<SinusoidFunction>(
      kindElement.Get<double>("Amplitude"), kindElement.Get<double>("Frequency"),
      kindElement.Get<double>("Phase", 0.0), kindElement.Get<double>("Offset", 0.0),
      ReadVariableRef(kindElement));
}

} // namespace Util
