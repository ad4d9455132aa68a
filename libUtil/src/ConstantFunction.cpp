#include "GranOO/Util/ConstantFunction.hpp"

#include "GranOO/Util/XmlElement.hpp"

namespace Util {

ConstantFunction::ConstantFunction(double value, Variable variable)
    : MathFunction(variable), value_(value) {}

double ConstantFunction::Value(double) const { return value_; }

std::unique_ptr<ConstantFunction> ConstantFunction::FromXml(const XmlElement& kindElement) {
  kindElement.CheckAttributes({"Value", "VariableRef"});
  return std::make_unique<ConstantFunction>(kindElement.Get<double>("Value"),
                                            ReadVariableRef(kindElement));
}

} // namespace Util
