#include "GranOO/DEM/HertzContact.hpp"

#include "GranOO/Util/StringConversion.hpp"

#include <cmath>

namespace DEM {

namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"YoungModulus", "double", "0", "Pa",
     "Hertz: Young's modulus of every element (> 0); 0: E and nu of each element's material "
     "(SetMaterial)"},
    {"PoissonRatio", "double", "0.17", "",
     "Hertz: Poisson's ratio of every element, in (-1, 0.5] (unused when YoungModulus is 0)"},
};

} // namespace

GRANOO_REGISTER_CONTACT_LAW(HertzContact, "Hertz",
                            "Hertz sphere/sphere and plane/sphere F = (4/3) E* sqrt(R*) "
                            "delta^1.5, E* of one material or of the two elements' materials "
                            "(thesis eqs 4.5-4.7)",
                            (attributeSpecs))

void HertzContact::CheckParameters(const std::vector<double>& p) const {
  using Util::StringConversion;
  if (!(p[0] >= 0.) || !std::isfinite(p[0]))
    throw ParameterError("YoungModulus",
                         "the Hertz law needs a positive YoungModulus, or 0 for the elements' "
                         "materials, not " + StringConversion::ToText(p[0]),
                         "give the elements' material modulus in Pa, e.g. 72.5e9 for silica");
  if (!(p[1] > -1. && p[1] <= 0.5))
    throw ParameterError("PoissonRatio",
                         "PoissonRatio must lie in (-1, 0.5], not " +
                             StringConversion::ToText(p[1]),
                         "e.g. 0.17");
}

void HertzContact::Configure(const std::vector<double>& p) {
  fromMaterials_ = p[0] == 0.;
  effectiveModulus_ = EffectiveModulus(p[0], p[1], p[0], p[1]); // eq 4.6, standard form
}

} // namespace DEM
