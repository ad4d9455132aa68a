#pragma once

#include <memory>
#include <string>
#include <vector>

namespace Util {

class XmlElement;

// A scalar function of one variable, the iteration number or the time (thesis Appendix B.6), used
// for loads and boundary conditions. In the input:
//
//   <MathFunction Id="TensionRamp">
//     <RampAndConstant Limit="1000." Constant="1.e9" VariableRef="Iteration"/>
//   </MathFunction>
//
// The child element picks the kind: Constant, RampAndConstant, Linear, Sinusoid,
// PiecewiseLinear. VariableRef is "Iteration" (the default) or "Time" (seconds).
class MathFunction {
public:
  enum class Variable { Iteration, Time };

  virtual ~MathFunction() = default;

  virtual double Value(double x) const = 0;
  // Value of the variable this function reads: the iteration number or the time in seconds.
  double ValueAt(long long iteration, double time) const;

  Variable VariableRef() const { return variable_; }
  // The MathFunction Id from the input; empty for a function built in code.
  const std::string& Id() const { return id_; }
  void SetId(std::string id) { id_ = std::move(id); }

  // Reads a <MathFunction Id="..."> element holding exactly one kind element. Unknown kinds,
  // unknown attributes and invalid values throw Util::Error at the offending element.
  static std::unique_ptr<MathFunction> FromXml(const XmlElement& mathFunctionElement);
  static std::vector<std::string> KindNames();
  // Reads VariableRef from a kind element ("Iteration" when absent).
  static Variable ReadVariableRef(const XmlElement& kindElement);
  static const char* VariableName(Variable variable);

protected:
  explicit MathFunction(Variable variable) : variable_(variable) {}

private:
  static std::unique_ptr<MathFunction> ReadKind(const XmlElement& kindElement);
  Variable variable_;
  std::string id_;
};

} // namespace Util
