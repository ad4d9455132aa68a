#include "GranOO/Util/MathFunction.hpp"

#include "GranOO/Util/ConstantFunction.hpp"
#include "GranOO/Util/LinearFunction.hpp"
#include "GranOO/Util/PiecewiseLinearFunction.hpp"
#include "GranOO/Util/RampAndConstant.hpp"
#include "GranOO/Util/SinusoidFunction.hpp"
#include "GranOO/Util/StringDistance.hpp"
#include "GranOO/Util/XmlElement.hpp"

namespace Util {
namespace {

using Reader = std::unique_ptr<MathFunction> (*)(const XmlElement&);

struct Kind {
  const char* name;
  Reader read;
};

template <class Function> std::unique_ptr<MathFunction> Read(const XmlElement& element) {
  return Function::FromXml(element);
}

const Kind kinds[] = {
    {"Constant", &Read<ConstantFunction>},
    {"Linear", &Read<LinearFunction>},
    {"PiecewiseLinear", &Read<PiecewiseLinearFunction>},
    {"RampAndConstant", &Read<RampAndConstant>},
    {"Sinusoid", &Read<SinusoidFunction>},
};

} // namespace

double MathFunction::ValueAt(long long iteration, double time) const {
  return Value(variable_ == Variable::Iteration ? static_cast<double>(iteration) : time);
}

const char* MathFunction::VariableName(Variable variable) {
  return variable == Variable::Iteration ? "Iteration" : "Time";
}

std::vector<std::string> MathFunction::KindNames() {
  std::vector<std::string> names;
  for (const Kind& kind : kinds)
    names.emplace_back(kind.name);
  return names;
}

MathFunction::Variable MathFunction::ReadVariableRef(const XmlElement& kindElement) {
  const std::string name = kindElement.Get("VariableRef", "Iteration");
  if (name == "Iteration") return Variable::Iteration;
  if (name == "Time") return Variable::Time;
  const std::vector<std::string> known{"Iteration", "Time"};
  std::string hint = StringDistance::DidYouMean(StringDistance::ClosestNames(name, known));
  throw Error("'" + name + "' is not a variable", kindElement.Where("VariableRef"),
              (hint.empty() ? std::string() : hint + ' ') + "use Iteration or Time");
}

std::unique_ptr<MathFunction> MathFunction::ReadKind(const XmlElement& kindElement) {
  for (const Kind& kind : kinds)
    if (kindElement.Name() == kind.name) return kind.read(kindElement);
  const std::vector<std::string> known = KindNames();
  std::string hint =
      StringDistance::DidYouMean(StringDistance::ClosestNames(kindElement.Name(), known));
  throw Error("unknown MathFunction kind", kindElement.Where(),
              (hint.empty() ? std::string() : hint + ' ') +
                  "known kinds: " + StringDistance::QuotedList(known));
}

std::unique_ptr<MathFunction> MathFunction::FromXml(const XmlElement& mathFunctionElement) {
  mathFunctionElement.CheckAttributes({"Id"});
  const std::string id = mathFunctionElement.Get<std::string>("Id");
  const std::vector<XmlElement> children = mathFunctionElement.Children();
  const std::string expected = "one of " + StringDistance::QuotedList(KindNames());
  if (children.empty())
    throw Error("MathFunction '" + id + "' defines no function", mathFunctionElement.Where(),
                "put one kind element inside it, " + expected);
  if (children.size() > 1)
    throw Error("MathFunction '" + id + "' holds a second function <" + children[1].Name() + ">",
                children[1].Where(), "a MathFunction holds exactly one kind element");
  std::unique_ptr<MathFunction> function = ReadKind(children.front());
  function->SetId(id);
  return function;
}

} // namespace Util
