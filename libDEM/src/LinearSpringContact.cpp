#include "GranOO/DEM/LinearSpringContact.hpp"

#include "GranOO/Util/StringConversion.hpp"

namespace DEM {

namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Stiffness", "double", std::nullopt, "N/m", "LinearSpring: normal stiffness k (> 0)"},
};

} // namespace

GRANOO_REGISTER_CONTACT_LAW(LinearSpringContact, "LinearSpring",
                            "Linear normal spring F = k delta, one k for every pair",
                            (attributeSpecs))

void LinearSpringContact::CheckParameters(const std::vector<double>& p) const {
  if (!(p[0] > 0.))
    throw ParameterError("Stiffness",
                         "the LinearSpring law needs a positive Stiffness, not " +
                             Util::StringConversion::ToText(p[0]),
                         "normal stiffness in N/m");
}

} // namespace DEM
