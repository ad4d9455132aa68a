#pragma once

#include "GranOO/DEM/ElementArrays.hpp"
#include "GranOO/DEM/LawParameterError.hpp"
#include "GranOO/Util/AttributeSpec.hpp"
#include "GranOO/Util/Factory.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace DEM {

struct BondArrays;

// Strain energies summed by a bond pass (docs/model.md, "Energies"), one slot per thread.
struct alignas(64) BondEnergy {
  double tension = 0., bending = 0., torsion = 0., spring = 0.;
};

// What one bond exerts at a given placement of its ends (the exact scalar form of a law).
struct BondResponse {
  Eigen::Vector3d force1 = Eigen::Vector3d::Zero();  // on element 1; element 2 gets -force1
  Eigen::Vector3d torque1 = Eigen::Vector3d::Zero(); // on element 1, at its centre
  Eigen::Vector3d torque2 = Eigen::Vector3d::Zero(); // on element 2, at its centre
  double axialForce = 0.;                            // tension positive
  double stressRatio = 0.;                           // >= 1: the bond breaks
};

// Stiffnesses of one bond as seen by each end, for the stable time step (thesis eq 4.13): a
// translational one [N/m] against the element's mass, a rotational one [N m/rad] against its
// inertia.
struct BondStiffness {
  double linear = 0., angular = 0.;
};

// One bond pass over a block of bonds: the law's bonds are those with bonds.law[i] == law.
struct BondPass {
  const ElementArrays& elements;
  BondArrays& bonds;
  std::uint8_t law;
  bool exclusive;  // every bond of the domain has this law (no masking needed)
  bool energy;     // add the strain energies
  double lookAhead; // dt: velocity-dependent forces use v + dt a, the predicted v_{n+1}
                    // (docs/decisions.md, "Damping")
};

// An interaction law carried by bonds: the extension point for new cohesive laws. A law is one
// class registered by name with GRANOO_REGISTER_BOND_LAW, which also registers the plugin
// ConvertBondTo<Name> that gives the law to a bond set; the law's attributes are declared once
// in that registration, so `granoo plugins` and the docs list them.
//
// A law owns its per-bond parameter columns (one value per bond of the domain, whatever its
// law; the base class keeps, resizes, renumbers, compares and saves them in the .gdd file by
// name), its vectorised pass over the bonds (Compute), its exact scalar form (Evaluate, the one
// the static solver differentiates) and its stiffness for the stable time step. The
// geometry shared by every law (ends, rest frame and length, last response, broken state)
// lives in BondArrays.
class BondLaw {
public:
  using ParameterError = LawParameterError;

  virtual ~BondLaw() = default;
  virtual std::unique_ptr<BondLaw> Clone() const = 0;

  // --- parameter columns
  std::size_t ColumnCount() const { return columns_.size(); }
  const std::string& ColumnName(std::size_t c) const { return columns_[c].name; }
  // Every mutable access counts as a change of the columns (Revision), so that a law may
  // cache what it derives from them.
  std::vector<double>& Column(std::size_t c) {
    ++revision_;
    return columns_[c].values;
  }
  const std::vector<double>& Column(std::size_t c) const { return columns_[c].values; }
  std::uint64_t Revision() const { return revision_; }
  void Resize(std::size_t bonds);
  // Keeps the bonds whose newIndex is not UINT32_MAX, in order.
  void KeepIf(const std::vector<std::uint32_t>& newIndex);
  bool SameColumns(const BondLaw& other) const;

  // --- derived columns: a cache of the law's other columns and the rest geometry, for its
  // pass (Beam's stiffnesses). A .gdd file leaves out a derived column that holds exactly its
  // derivation, and loading recomputes it.
  virtual bool IsDerived(std::size_t column) const {
    (void)column;
    return false;
  }
  // The value of derived `column` for `bond`, a bond of this law.
  virtual double Derive(std::size_t column, const BondArrays& bonds, std::uint32_t bond) const;
  // Whether derived column c holds, bit for bit, its derivation for every bond whose law id is
  // `id` and 0 for the others.
  bool HoldsDerivation(std::size_t c, const BondArrays& bonds, std::uint8_t id) const;
  // Sets derived column c so (the column and the bond arrays must have the same length).
  void RestoreDerivation(std::size_t c, const BondArrays& bonds, std::uint8_t id);

  // --- parameters: the values of the attributes declared in the law's registration, in order
  // Throws ParameterError for a non-physical set.
  virtual void CheckParameters(const std::vector<double>& parameters) const { (void)parameters; }
  // Gives bond `bond` (already tied, rest geometry recorded) this law's parameters.
  virtual void Assign(const ElementArrays& elements, BondArrays& bonds, std::uint32_t bond,
                      const std::vector<double>& parameters) = 0;

  // --- dynamics
  // Called once per pass, before any Compute (serially): size scratch space, gather what
  // every block reads per element.
  virtual void Prepare(const BondPass& pass) { (void)pass; }
  // Writes the response (force1, torque1, torque2, axialForce, stressRatio) of this law's
  // intact bonds in [begin, end) into their own slots only: blocks run in parallel.
  virtual void Compute(const BondPass& pass, long begin, long end, BondEnergy& energy) = 0;
  virtual BondResponse Evaluate(const BondArrays& bonds, std::uint32_t bond,
                                const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1,
                                const Eigen::Vector3d& p2, const Eigen::Quaterniond& q2) const = 0;
  virtual BondStiffness StableStiffness(const BondArrays& bonds, std::uint32_t bond) const = 0;

protected:
  explicit BondLaw(const std::vector<std::string>& columnNames);

private:
  struct NamedColumn {
    std::string name;
    std::vector<double> values;
    bool operator==(const NamedColumn& o) const { return name == o.name && values == o.values; }
  };
  std::vector<NamedColumn> columns_;
  std::uint64_t revision_ = 0;
};

// Clone for a copyable law class.
template <class Derived> class BondLawBase : public BondLaw {
public:
  std::unique_ptr<BondLaw> Clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }

protected:
  using BondLaw::BondLaw;
};

using BondLawFactory = Util::Factory<BondLaw>;

// Registers law Class under Name in BondLawFactory, and the plugin "ConvertBondTo" Name (with
// PlugInAliases) whose attributes are Bond3DSet followed by Attributes.
struct BondLawRegistration {
  BondLawRegistration(BondLawFactory::Entry law, std::vector<std::string> plugInAliases);
};

} // namespace DEM

#define GRANOO_BOND_LAW_CONCAT_(a, b) a##b
#define GRANOO_BOND_LAW_CONCAT(a, b) GRANOO_BOND_LAW_CONCAT_(a, b)
// GRANOO_REGISTER_BOND_LAW(BeamLaw, "Beam", ({"ConvertBondToBeam3D"}), "doc", (attributes))
#define GRANOO_REGISTER_BOND_LAW(Class, Name, PlugInAliases, Doc, Attributes)                      \
  namespace {                                                                                      \
  const ::DEM::BondLawRegistration GRANOO_BOND_LAW_CONCAT(granooBondLawRegistration_, __LINE__)(  \
      {Name, {}, Doc, std::vector<::Util::AttributeSpec> Attributes,                               \
       ::DEM::BondLawFactory::CreatorOf<Class>()},                                                 \
      std::vector<std::string> PlugInAliases);                                                     \
  }
