#pragma once

#include "GranOO/Util/MathFunction.hpp"

#include <memory>

namespace Util {

// f(x) = Value.  XML: <Constant Value="..." [VariableRef="Iteration|Time"]/>
class ConstantFunction : public MathFunction {
public:
  explicit ConstantFunction(double value, Variable variable = Variable::Iteration);

  double Value(double x) const override;
  double ConstantValue() const { return value_; }

  static std::unique_ptr<ConstantFunction> FromXml(const XmlElement& kindElement);

private:
  double value_;
};

} // namespace Util
