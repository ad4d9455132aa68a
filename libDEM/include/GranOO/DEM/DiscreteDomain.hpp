#pragma once

#include "GranOO/DEM/BondArrays.hpp"
#include "GranOO/DEM/ContactArrays.hpp"
#include "GranOO/DEM/ElementArrays.hpp"
#include "GranOO/DEM/SetOf.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace DEM {

class DiscreteElement;
class Bond;

// Totals refreshed by the step plugins (J). Strain energies are the closed forms of the linear
// beam (thesis Appendix D); external work accumulates loads and boundary-condition reactions
// (eq D.3).
struct EnergyAccount {
  double kineticLinear = 0., kineticAngular = 0.;
  double tension = 0., bending = 0., torsion = 0., spring = 0.;
  double externalWork = 0.;
  double Kinetic() const { return kineticLinear + kineticAngular; }
  double Strain() const { return tension + bending + torsion + spring; }
};

// Owns every discrete element and bond of a simulation in contiguous arrays, the named sets,
// the clock and the element -> bond adjacency used to gather bond reactions (thesis §2.4.2).
// DiscreteElement and Bond are handles (domain + index) over this storage.
class DiscreteDomain {
public:
  static constexpr const char* GlobalSetId = "Global";

  // --- elements
  std::uint32_t AddSphere(const Eigen::Vector3d& position, double radius, double density,
                          const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity());
  std::size_t ElementCount() const { return elements_.Size(); }
  DiscreteElement Element(std::uint32_t index);
  ElementArrays& Elements() { return elements_; }
  const ElementArrays& Elements() const { return elements_; }
  // A plane element (ElementShape::Plane): the half-space behind the plane through point with
  // outward normal `normal` (any length > 0); its orientation turns x onto the normal.
  std::uint32_t AddPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  void SetDensity(std::uint32_t index, double density); // mass and inertia follow (spheres)
  // Adds a material (Util::Error when non-physical, or when a different material already has
  // its name; the same one again returns its id) and returns its id for SetMaterial (>= 1).
  std::uint16_t AddMaterial(const Material& material);
  // Gives element `index` material `id`; a sphere takes the material's density.
  void SetMaterial(std::uint32_t index, std::uint16_t id);
  // Makes the domain periodic along box.periodic (docs/model.md, "Periodic domains"); a box
  // with no periodic axis makes it aperiodic again. Util::Error for a non-physical box, a
  // period shorter than twice the longest bond or than four times the largest radius (a pair
  // would meet two images of itself), or a plane whose normal is not perpendicular to every
  // periodic axis.
  void SetPeriodicity(const PeriodicBox& box);
  const PeriodicBox& Periodicity() const { return elements_.periodicity; }
  // Current positions and orientations become the reference of displacements and BCs.
  void ResetReferenceState();
  // Removes elements (and the bonds touching them) from the arrays and from every set;
  // remaining indices are renumbered, preserving order. Whoever keeps indices follows with
  // the renumbering of the last removal (new index of each old one, UINT32_MAX: removed);
  // Removals() counts them (ComputeProblem tells its plugins, PlugIn::ElementsRemoved).
  void RemoveElements(const std::vector<std::uint32_t>& indices);
  std::uint64_t Removals() const { return removals_; }
  const std::vector<std::uint32_t>& LastElementRenumbering() const { return newElement_; }
  const std::vector<std::uint32_t>& LastBondRenumbering() const { return newBond_; }

  // --- bonds
  // Ties two elements with a Plain bond whose rest geometry is their current placement.
  std::uint32_t AddBond(std::uint32_t first, std::uint32_t second);
  std::size_t BondCount() const { return bonds_.Size(); }
  std::size_t BrokenBondCount() const;
  Bond GetBond(std::uint32_t index);
  BondArrays& Bonds() { return bonds_; }
  const BondArrays& Bonds() const { return bonds_; }
  // Gives a bond a registered law (BondLawFactory) with the values of the law's declared
  // attributes, in order (trailing optional ones may be left out: their defaults apply); the
  // law is added to the domain on first use. Throws Util::Error for
  // an unknown law or a non-physical parameter. "Plain" removes the bond's law.
  void SetBondLaw(std::uint32_t bond, const std::string& law,
                  const std::vector<double>& parameters);
  // The two standard laws: SetBondLaw(bond, "Beam", {E, radiusRatio, nu, sigma_f, 0,
  // bendingSection}) and SetBondLaw(bond, "Spring", {k}).
  void MakeBeam(std::uint32_t bond, double youngModulus, double poissonRatio, double radiusRatio,
                double failureStress, double bendingSection = 0.);
  void MakeSpring(std::uint32_t bond, double stiffness);
  // The domain's law of a given class, nullptr when no bond has ever carried it.
  template <class Law> Law* FindBondLaw() { return bonds_.laws.As<Law>(); }
  template <class Law> const Law* FindBondLaw() const { return bonds_.laws.As<Law>(); }
  void Break(std::uint32_t bond);
  // How many bonds carry each law id (Plain included), recounted after bonds or laws change.
  const std::vector<std::size_t>& BondLawCounts();

  // Element -> incident bonds (compressed rows), rebuilt lazily after bonds change.
  struct Adjacency {
    std::vector<std::uint32_t> start; // size ElementCount()+1
    std::vector<std::uint32_t> bond;  // incident bond indices, sorted per element
    std::vector<std::uint8_t> second; // 1 where the element is the bond's second end
  };
  const Adjacency& GetAdjacency();

  // --- contacts found by the last detection (ContactUpdate)
  ContactArrays& Contacts() { return contacts_; }
  const ContactArrays& Contacts() const { return contacts_; }
  std::size_t ContactCount() const { return contacts_.Size(); }

  // --- named sets ("Global" is implicit and always holds everything)
  ElementSet& CreateElementSet(const std::string& id); // error if it exists
  BondSet& CreateBondSet(const std::string& id);
  bool HasElementSet(const std::string& id) const;
  bool HasBondSet(const std::string& id) const;
  // Lookup by id; "Global" returns all. A thesis-style shape-prefixed id ("Cylinder-xMin") also
  // finds "xMin". Unknown ids throw Util::Error listing the known ones.
  ElementSet GetElementSet(const std::string& id) const;
  BondSet GetBondSet(const std::string& id) const;
  ElementSet& ElementSetRef(const std::string& id);
  const std::map<std::string, ElementSet>& ElementSets() const { return elementSets_; }
  const std::map<std::string, BondSet>& BondSets() const { return bondSets_; }
  std::vector<std::string> SetsOfElement(std::uint32_t index) const;
  std::vector<std::string> SetsOfBond(std::uint32_t index) const;

  // --- clock
  double time = 0.;
  std::int64_t iteration = 0;
  double timeStep = 0.;
  EnergyAccount energy;
  // Whether the stored accelerations are those of the last step (velocity Verlet needs a_{n-1});
  // false on a new sample, so the first integration keeps the initial velocities as v_0.
  bool linearAccelerationKnown = false, angularAccelerationKnown = false;

  void Clear();
  bool operator==(const DiscreteDomain& other) const;

  // Util::Error naming `call`, the index and the count unless index < ElementCount()
  // (BondCount()): the checks of the object API, on in every build.
  void CheckElementIndex(std::uint32_t index, const char* call) const {
    if (index >= elements_.Size()) ThrowIndexError("element", index, elements_.Size(), call);
  }
  void CheckBondIndex(std::uint32_t index, const char* call) const {
    if (index >= bonds_.Size()) ThrowIndexError("bond", index, bonds_.Size(), call);
  }

private:
  [[noreturn]] static void ThrowIndexError(const char* what, std::uint32_t index,
                                           std::size_t count, const char* call);
  void CheckPlaneAcrossPeriods(std::uint32_t plane) const;
  void InvalidateAdjacency() { adjacencyValid_ = lawCountsValid_ = false; }

  ElementArrays elements_;
  BondArrays bonds_;
  ContactArrays contacts_;
  std::map<std::string, ElementSet> elementSets_;
  std::map<std::string, BondSet> bondSets_;
  Adjacency adjacency_;
  bool adjacencyValid_ = false;
  std::vector<std::size_t> lawCounts_;
  bool lawCountsValid_ = false;
  std::uint64_t removals_ = 0;
  std::vector<std::uint32_t> newElement_, newBond_; // the last removal's renumbering

  friend class DomainFile;
};

} // namespace DEM
