#pragma once

#include "GranOO/Util/MathFunction.hpp"

#include <memory>

namespace Util {

// "An affine function, then a constant" (thesis Appendix B.6; meaning inferred from the name):
//   f(x) = Constant · x / Limit   for x < Limit,
//   f(x) = Constant               for x >= Limit.     Limit must be > 0.
// XML: <RampAndConstant Limit="1000." Constant="1.e9" [VariableRef="Iteration|Time"]/>
class RampAndConstant : public MathFunction {
public:
  // Throws Util::Error unless limit > 0 (and finite).
  RampAndConstant(double limit, double constant, Variable variable = Variable::Iteration);

  double Value(double x) const override;
  double Limit() const { return limit_; }
  double Constant() const { return constant_; }

  static std::unique_ptr<RampAndConstant> FromXml(const XmlElement& kindElement);

private:
  double limit_;
  double constant_;
};

} // namespace Util
