#include "GranOO/Util/RampAndConstant.hpp"

#include "GranOO/Util/StringConversion.hpp"
#include "GranOO/Util/XmlElement.hpp"

#include <cmath>

namespace Util {

RampAndConstant::RampAndConstant(double limit, double constant, Variable variable)
    : MathFunction(variable), limit_(limit), constant_(constant) {
  if (!(limit > 0.0) || !std::isfinite(limit))
    throw Error("Limit must be > 0, got " + StringConversion::ToText(limit), {},
                "Limit is the value of the variable where the ramp reaches Constant");
}

// Thesis Appendix B.6 (meaning inferred from the name): Constant·x/Limit below Limit, Constant
// from Limit on.
double RampAndConstant::Value(double x) const {
  return x < limit_ ? constant_ * x / limit_ : constant_;
}

std::unique_ptr<RampAndConstant> RampAndConstant::FromXml(const XmlElement& kindElement) {
  kindElement.CheckAttributes({"Limit", "Constant", "VariableRef"});
  const double limit = kindElement.Get<double>("Limit");
  const double constant = kindElement.Get<double>("Constant");
  const Variable variable = ReadVariableRef(kindElement);
  try {
    return std::make_unique<RampAndConstant>(limit, constant, variable);
  } catch (const Error& error) {
    throw Error(error.Message(), kindElement.Where("Limit"), error.Hint());
  }
}

} // namespace Util
