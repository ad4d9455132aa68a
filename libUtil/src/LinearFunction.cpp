#include "GranOO/Util/LinearFunction.hpp"

#include "GranOO/Util/XmlElement.hpp"

namespace Util {

LinearFunction::LinearFunction(double slope, double intercept, Variable variable)
    : MathFunction(variable), slope_(slope), intercept_(intercept) {}

double LinearFunction::Value(double x) const { return slope_ * x + intercept_; }

std::unique_ptr<LinearFunction> LinearFunction::FromXml(const XmlElement& kindElement) {
  kindElement.CheckAttributes({"Slope", "Intercept", "VariableRef"});
  return std::make_unique<LinearFunction>(kindElement.Get<double>("Slope"),
                                          kindElement.Get<double>("Intercept", 0.0),
                                          ReadVariableRef(kindElement));
}

} // namespace Util
