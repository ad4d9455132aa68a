#pragma once

#include "GranOO/DEM/ContactLaw.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/NeighbourGrid.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace DEM {

struct ContactOptions {
  double dampingRatio = 0.;       // alpha of eq 4.8, in [0, 1): the default of every pair law
  bool limitForce = false;        // forbid an attractive total force as a damped contact opens
  bool progressiveRupture = true; // Fig 4.7; false: a broken pair touches at once
  double skin = 0.2;              // Verlet skin, a fraction of the mean radius (> 0)
  double friction = 0.;           // Coulomb coefficient mu, the default of every pair law (0: none)
  double tangentialStiffness = 2. / 7.; // k_t / k_n of the friction's spring, in (0, 1]
};

// One row of the pair-law table (thesis Table 4.2): the unbonded pairs with one element in the
// element set `first` and the other in `second` ("Global": any element) interact by the
// registered contact law `law` with the values of its declared attributes, in order, or not at
// all when law is "None". A row without a damping ratio (friction coefficient) takes
// ContactOptions::dampingRatio (friction).
struct ContactPairLaw {
  std::string first = "Global", second = "Global";
  std::string law;
  std::vector<double> parameters;
  std::optional<double> dampingRatio;
  std::optional<double> friction; // Coulomb coefficient; default ContactOptions::friction
};

// Detects the overlapping pairs of elements that are not tied by an intact bond (crack closure
// included: a broken bond's pair can touch again, thesis §3.1) with a Verlet list over an O(N)
// cell grid, fills domain.Contacts() and adds the normal repulsion of the pair's contact law
// (and a viscous damping) to both elements. Contacts are unilateral: separated pairs exert
// nothing. Sphere/sphere pairs overlap by R1 + R2 - |O1O2|; a plane element and a sphere by
// R - (O_s - O_p) . n (n: the plane's normal; the plane is a half-space, the contact's first
// element and normal n). The first row of the pair-law table that matches a pair chooses its
// law; a pair that no row matches does not interact. Rows with a friction coefficient add
// Coulomb friction with a tangential spring (CoulombFriction), carried from step to step.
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
  // One law for every pair: the registered contact law `law` (ContactLawFactory) with the
  // values of its declared attributes, in order. Throws Util::Error for an unknown law or a
  // non-physical parameter.
  ContactUpdate(const std::string& law, const std::vector<double>& parameters,
                const Options& options = {});
  // A pair-law table (checked likewise; "None" rows have no parameters).
  ContactUpdate(std::vector<ContactPairLaw> table, const Options& options = {});
  // Util::Error before any step when the table names a set the domain lacks (listing its
  // sets), or when a law that reads the elements' materials may meet an element without one.
  void Check(const DiscreteDomain& domain) const;
  void Apply(DiscreteDomain& domain);
  std::size_t Rebuilds() const { return rebuilds_; } // Verlet list builds so far
  std::size_t CandidateCount() const { return candidates_.size() + planeCandidates_.size(); }

private:
  struct Row {
    std::string law; // registered name, or "None"
    std::unique_ptr<ContactLaw> contactLaw;
    double dampingRatio = 0.;
    std::uint64_t first = 0, second = 0; // set bits (0: any element)
    std::string firstSet, secondSet;
  };
  using Pair = std::pair<std::uint32_t, std::uint32_t>;

  std::uint64_t SetBit(const std::string& set);
  void MarkSets(DiscreteDomain& domain);
  // The row of the table that chooses the law of (i, j), or -1 when none does.
  int RowOf(std::uint32_t i, std::uint32_t j) const;
  bool NeedsRebuild(const DiscreteDomain& domain);
  static void CheckPeriods(const ElementArrays& e, double reach);
  // The candidate pairs closer than their reach plus the skin, those an intact bond ties left
  // out (they never touch while it holds).
  void Rebuild(const DiscreteDomain& domain);
  // The pairs whose bonds broke since the last build or call, into the sorted candidates.
  void AddBrokenPairs(const DiscreteDomain& domain);
  struct CollectScratch {
    std::vector<double> margin;          // per candidate: squared distance - reach^2
    std::vector<std::uint32_t> touching; // the candidates with margin < 0, from begin
    std::size_t planePairs = 0;          // plane contacts found (the last block only)
  };
  // Into scratch.touching, the candidates of [begin, end) that may touch.
  void Touching(const ElementArrays& e, std::size_t begin, std::size_t end, bool periodic,
                CollectScratch& scratch) const;
  // Appends to out the touching candidates of one unbonded law in one vectorised loop.
  void AddTouching(const ElementArrays& e, std::size_t begin, bool periodic,
                   const CollectScratch& scratch, ContactArrays& out) const;
  // The overlapping candidates [begin, end) (and, with planes, the plane pairs) into out.
  void Collect(const DiscreteDomain& domain, std::size_t begin, std::size_t end, bool planes,
               CollectScratch& scratch, ContactArrays& out) const;
  // The kinematics_ of elements [begin, end).
  void Predict(const DiscreteDomain& domain, std::size_t begin, std::size_t end);
  // Every row's law over the contacts [begin, end), with the friction (springs carried),
  // their forces and torques into load (zeroed first).
  void Evaluate(DiscreteDomain& domain, long begin, long end, std::vector<ContactLoad>& load);
  void AddLoads(ElementArrays& e, std::size_t begin, std::size_t end) const;

  std::vector<Row> rows_;
  std::vector<std::string> lawNames_; // per row (ContactArrays::lawNames)
  std::vector<double> friction_, damping_; // per row, mu and alpha (CoulombFriction)
  bool frictional_ = false;      // some row has friction
  std::vector<std::uint32_t> firstBefore_, secondBefore_; // the last step's contacts...
  Vec3Array shearBefore_;                                 // ... and their springs
  std::vector<std::string> sets_; // the element sets the table names, bit k = sets_[k]
  std::vector<std::uint64_t> membership_; // per element, the bits of its sets
  Options options_;
  NeighbourGrid grid_;
  std::vector<Pair> candidates_;      // sphere pairs (i < j)
  std::vector<Pair> planeCandidates_; // (plane, sphere)
  std::vector<std::uint32_t> sortStart_; // Rebuild's sorting scratch
  std::vector<Pair> sortScratch_;
  std::vector<std::vector<Pair>> shares_; // Rebuild's candidates per thread
  std::vector<std::uint32_t> planes_;
  Vec3Array built_; // positions at the last build (planes: only along their normal)
  std::vector<double> builtRadius_; // radii at the last build (a growing sphere reaches farther)
  std::vector<Eigen::Quaterniond> builtPlaneOrientation_;
  double skin_ = 0.;
  std::size_t rebuilds_ = 0;
  std::vector<std::uint8_t> brokenKnown_; // per bond: broken when last seen
  std::size_t brokenSeen_ = 0;            // DiscreteDomain::BrokenBondCount() then
  std::uint64_t removals_ = 0; // DiscreteDomain::Removals() at the last build
  const DiscreteDomain::Adjacency* adjacency_ = nullptr; // the domain's, for this Apply
  std::vector<ContactKinematics> kinematics_;              // per element, this step
  std::vector<CollectScratch> scratch_;                   // per thread
  std::vector<ContactArrays> parts_;                     // per thread: contacts found
  std::vector<std::vector<ContactLoad>> loads_;          // per block: forces gathered
  long planePairsFrom_ = 0; // the contacts from here on are plane pairs
};

} // namespace DEM
