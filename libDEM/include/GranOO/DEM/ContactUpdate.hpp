#pragma once

#include "GranOO/DEM/ContactLaw.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/NeighbourGrid.hpp"

#include <memory>
#include <string>
#include <vector>

namespace DEM {

// Detects the overlapping pairs of spheres that are not tied by an intact bond (crack closure
// included: a broken bond's pair can touch again, thesis §3.1) with an O(N) cell grid, fills
// domain.Contacts() and adds the normal repulsion of its contact law (and a viscous damping)
// to both elements. Contacts are unilateral: separated pairs exert nothing.
class ContactUpdate {
public:
  // The registered contact law `law` (ContactLawFactory) with the values of its declared
  // attributes, in order, and the damping ratio of eq 4.8 (in [0, 1)); limitForce forbids an
  // attractive total force at the end of a damped contact. Throws Util::Error for an unknown
  // law or a non-physical parameter.
  ContactUpdate(const std::string& law, const std::vector<double>& parameters,
                double dampingRatio = 0., bool limitForce = false);
  void Apply(DiscreteDomain& domain);
  const ContactLaw& Law() const { return *law_; }

private:
  std::string name_;
  std::unique_ptr<ContactLaw> law_;
  double dampingRatio_ = 0.;
  bool limitForce_ = false;
  NeighbourGrid grid_;
};

} // namespace DEM
