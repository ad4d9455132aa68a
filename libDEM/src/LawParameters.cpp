#include "GranOO/DEM/LawParameters.hpp"

#include "GranOO/DEM/LawParameterError.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringConversion.hpp"

namespace DEM {

std::vector<double> ReadLawParameters(
    const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& attributes,
    const std::function<void(const std::vector<double>&)>& check) {
  std::vector<double> parameters;
  for (const Util::AttributeSpec& spec : attributes) {
    if (spec.IsRequired() && !element.Has(spec.name))
      throw Util::Error("required attribute is missing", element.Where(spec.name),
                        "add " + spec.name + "=\"...\" (" + spec.doc + ")");
    parameters.push_back(element.Has(spec.name)
                             ? element.Get<double>(spec.name)
                             : *Util::StringConversion::ToDouble(*spec.defaultValue));
  }
  try {
    check(parameters);
  } catch (const LawParameterError& e) {
    throw Util::Error(e.what(), element.Where(e.attribute), e.hint);
  }
  return parameters;
}

std::string DescribeLawParameters(const std::vector<Util::AttributeSpec>& attributes,
                                  const std::vector<double>& parameters) {
  std::string text;
  for (std::size_t k = 0; k < attributes.size(); ++k)
    text += (k ? ", " : "") + attributes[k].name + " = " +
            Util::StringConversion::ToText(parameters[k]) +
            (attributes[k].unit.empty() ? "" : " " + attributes[k].unit);
  return text;
}

} // namespace DEM
