#pragma once

#include "GranOO/DEM/ContactLaw.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/NeighbourGrid.hpp"

#include <memory>
#include <string>
#include <vector>

namespace DEM {

struct ContactOptions {
  double dampingRatio = 0.;       // alpha of eq 4.8, in [0, 1)
  bool limitForce = false;        // forbid an attractive total force as a damped contact opens
  bool progressiveRupture = true; // Fig 4.7; false: a broken pair touches at once
  double skin = 0.2;              // Verlet skin, a fraction of the mean radius (> 0)
};

// Detects the overlapping pairs of spheres that are not tied by an intact bond (crack closure
// included: a broken bond's pair can touch again, thesis §3.1) with an O(N) cell grid, fills
// domain.Contacts() and adds the normal repulsion of its contact law (and a viscous damping)
// to both elements. Contacts are unilateral: separated pairs exert nothing.
//
// Progressive rupture (thesis §4.3.2, Fig 4.7): a beam that breaks while its two spheres
// overlap leaves a repulsive spring of zero force, whose free length is the distance at the
// break (BondArrays::releaseLength); it lasts until the spheres no longer overlap, then the pair
// follows its contact law. Here the spring is the contact law itself with the overlap counted
// from that length, so that with the Continuous law it is the thesis's spring of eq 4.4, and
// every transition starts at zero force.

class ContactUpdate {
public:
  using Options = ContactOptions;
  // The registered contact law `law` (ContactLawFactory) with the values of its declared
  // attributes, in order. Throws Util::Error for an unknown law or a non-physical parameter.
  ContactUpdate(const std::string& law, const std::vector<double>& parameters,
                const Options& options = {});
  void Apply(DiscreteDomain& domain);
  std::size_t Rebuilds() const { return rebuilds_; } // Verlet list builds so far
  std::size_t CandidateCount() const { return candidates_.size(); }

private:
  bool NeedsRebuild(const ElementArrays& e) const;
  void Rebuild(const ElementArrays& e);

  std::string name_;
  std::unique_ptr<ContactLaw> law_;
  Options options_;
  NeighbourGrid grid_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> candidates_;
  Vec3Array built_; // positions at the last build
  double skin_ = 0.;
  std::size_t rebuilds_ = 0;
};

} // namespace DEM
