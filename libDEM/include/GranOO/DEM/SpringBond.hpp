#pragma once

#include "GranOO/DEM/Bond.hpp"

namespace DEM {

// Handle over a bond carrying a linear axial spring: force k (L - L0) along the chord.
class SpringBond : public Bond {
public:
  SpringBond(DiscreteDomain& domain, std::uint32_t index); // contract: the bond is a Spring
  double GetStiffness() const { return B().axial[index_]; }
};

} // namespace DEM
