#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace DEM {

// Handle over one bond of a DiscreteDomain (thesis §2.4.2). BeamBond and SpringBond add the
// accessors of their law; the laws run in BondUpdate over all bonds at once.
class Bond {
public:
  Bond(DiscreteDomain& domain, std::uint32_t index) : domain_(&domain), index_(index) {
    domain.CheckBondIndex(index, "Bond");
  }

  std::uint32_t GetIndex() const { return index_; }
  // The name of the bond's law ("Plain" when it has none: the bond only records a tie).
  const std::string& GetLawName() const { return B().LawName(index_); }
  std::uint32_t GetFirst() const { return B().first[index_]; }
  std::uint32_t GetSecond() const { return B().second[index_]; }
  std::uint32_t GetOtherElement(std::uint32_t element) const;
  double GetRestLength() const { return B().restLength[index_]; }
  bool IsBroken() const { return B().broken[index_] != 0; }
  std::int64_t GetBrokenIteration() const { return B().brokenIteration[index_]; }
  double GetBrokenTime() const { return B().brokenTime[index_]; }
  Geom::Point GetBrokenPosition() const;
  // Last force and torques applied to each end, global frame.
  Geom::Vector GetForceOnFirst() const { return Geom::Vector(B().force1.Get(index_)); }
  Geom::Vector GetForceOnSecond() const { return Geom::Vector(-B().force1.Get(index_)); }
  Geom::Vector GetTorqueOnFirst() const { return Geom::Vector(B().torque1.Get(index_)); }
  Geom::Vector GetTorqueOnSecond() const { return Geom::Vector(B().torque2.Get(index_)); }
  double GetAxialForce() const { return B().axialForce[index_]; }
  std::vector<std::string> GetSets() const { return domain_->SetsOfBond(index_); }

protected:
  BondArrays& B() const { return domain_->Bonds(); }
  DiscreteDomain* domain_;
  std::uint32_t index_;
};

} // namespace DEM
