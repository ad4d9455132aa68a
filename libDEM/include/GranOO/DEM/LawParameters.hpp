#pragma once

#include "GranOO/Util/AttributeSpec.hpp"
#include "GranOO/Util/XmlElement.hpp"

#include <functional>
#include <string>
#include <vector>

namespace DEM {

// The parameters of a bond or contact law read from an input element: each of the law's
// declared (double) attributes as written, else its default, in declaration order. `check`
// (the law's CheckParameters) may throw LawParameterError, reported as a Util::Error at the
// attribute's line with its hint.
std::vector<double> ReadLawParameters(
    const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& attributes,
    const std::function<void(const std::vector<double>&)>& check);

// "YoungModulus = 1e+09 Pa, PoissonRatio = 0.3" for a log line.
std::string DescribeLawParameters(const std::vector<Util::AttributeSpec>& attributes,
                                  const std::vector<double>& parameters);

} // namespace DEM
