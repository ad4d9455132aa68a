#include "GranOO/DEM/HertzContact.hpp"

#include "GranOO/Util/StringConversion.hpp"

namespace DEM {

namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"YoungModulus", "double", std::nullopt, "Pa", "Hertz: Young's modulus of the elements (> 0)"},
    {"PoissonRatio", "double", "0.17", "", "Hertz: Poisson's ratio of the elements, in (-1, 0.5]"},
};

} // namespace

GRANOO_REGISTER_CONTACT_LAW(HertzContact, "Hertz",
                            "Hertz sphere/sphere F = (4/3) E* sqrt(R*) delta^1.5, the elements "
                            "of one material (thesis eqs 4.5-4.7)",
                            (attributeSpecs))

void HertzContact::CheckParameters(const std::vector<double>& p) const {
  using Util::StringConversion;
  if (!(p[0] > 0.))
    throw ParameterError("YoungModulus",
                         "the Hertz law needs a positive YoungModulus, not " +
                             StringConversion::ToText(p[0]),
                         "give the elements' material modulus in Pa, e.g. 72.5e9 for silica");
  if (!(p[1] > -1. && p[1] <= 0.5))
    throw ParameterError("PoissonRatio",
                         "PoissonRatio must lie in (-1, 0.5], not " +
                             StringConversion::ToText(p[1]),
                         "e.g. 0.17");
}

void HertzContact::Configure(const std::vector<double>& p) {
  effectiveModulus_ = EffectiveModulus(p[0], p[1], p[0], p[1]); // eq 4.6, standard form
}

} // namespace DEM
