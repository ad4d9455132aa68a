#pragma once

#include "GranOO/Util/MathFunction.hpp"

#include <memory>

namespace Util {

// f(x) = Slope · x + Intercept.
// XML: <Linear Slope="..." [Intercept="0"] [VariableRef="Iteration|Time"]/>
class LinearFunction : public MathFunction {
public:
  LinearFunction(double slope, double intercept, Variable variable = Variable::Iteration);

  double Value(double x) const override;
  double Slope() const { return slope_; }
  double Intercept() const { return intercept_; }

  static std::unique_ptr<LinearFunction> FromXml(const XmlElement& kindElement);

private:
  double slope_;
  double intercept_;
};

} // namespace Util
