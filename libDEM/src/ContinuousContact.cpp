#include "GranOO/DEM/ContinuousContact.hpp"

#include "GranOO/Util/StringConversion.hpp"

#include <cmath>

namespace DEM {

namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"YoungModulus", "double", "0", "Pa",
     "macroscopic Young's modulus E of the material (> 0): K = 4 E R1 R2 / (R1 + R2); 0: each "
     "element's material modulus, K = K1 K2 / (K1 + K2) with K_n = 4 E_n R_n"},
};

} // namespace

GRANOO_REGISTER_CONTACT_LAW(ContinuousContact, "Continuous",
                            "Linear contact of a continuous material, K = 4 E R1 R2 / (R1 + R2) "
                            "(thesis eqs 4.1-4.4)",
                            (attributeSpecs))

void ContinuousContact::CheckParameters(const std::vector<double>& p) const {
  if (!(p[0] >= 0.) || !std::isfinite(p[0]))
    throw ParameterError("YoungModulus",
                         "the Continuous law needs a positive YoungModulus, or 0 for the "
                         "elements' materials, not " +
                             Util::StringConversion::ToText(p[0]),
                         "the material's macroscopic modulus in Pa, e.g. 72.5e9 for silica");
}

} // namespace DEM
