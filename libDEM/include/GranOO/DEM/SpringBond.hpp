#pragma once

#include "GranOO/DEM/Bond.hpp"
#include "GranOO/DEM/SpringLaw.hpp"

namespace DEM {

// Handle over a bond carrying a linear axial spring (SpringLaw): force k (L - L0) along the
// chord.
class SpringBond : public Bond {
public:
  SpringBond(DiscreteDomain& domain, std::uint32_t index); // contract: the bond is a Spring
  double GetStiffness() const { return law_->Column(SpringLaw::Stiffness)[index_]; }

private:
  const SpringLaw* law_;
};

} // namespace DEM
