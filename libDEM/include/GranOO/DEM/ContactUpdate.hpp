#pragma once

#include "GranOO/DEM/ContactArrays.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/NeighbourGrid.hpp"

namespace DEM {

// Detects the overlapping pairs of spheres that are not tied by an intact bond (crack closure
// included: a broken bond's pair can touch again, SPEC §4.1) with an O(N) cell grid, fills
// domain.Contacts() and adds the normal repulsion (and its viscous damping) to both elements.
// Contacts are unilateral: separated pairs exert nothing.
class ContactUpdate {
public:
  struct Law {
    ContactKind kind = ContactKind::Hertz;
    double stiffness = 0.;   // LinearSpring: k [N/m]
    double youngModulus = 0.; // Hertz: the elements' material (one material per run)
    double poissonRatio = 0.;
    double damping = 0.;     // normal viscous coefficient [N s/m]
  };
  void Apply(DiscreteDomain& domain, const Law& law);

private:
  NeighbourGrid grid_;
};

} // namespace DEM
