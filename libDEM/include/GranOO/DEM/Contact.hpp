#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include <cstdint>

namespace DEM {

// Handle over one contact found by the last detection (thesis §2.4.2 Interaction/Contact). The
// contact law (ContactLaw) runs in ContactUpdate over all contacts at once; a handle is valid
// until the next detection.
class Contact {
public:
  Contact(DiscreteDomain& domain, std::uint32_t index) : domain_(&domain), index_(index) {}

  std::uint32_t GetIndex() const { return index_; }
  const std::string& GetLawName() const { return C().lawNames[C().law[index_]]; }
  std::uint32_t GetFirst() const { return C().first[index_]; }
  std::uint32_t GetSecond() const { return C().second[index_]; }
  double GetOverlap() const { return C().overlap[index_]; }
  double GetNormalForce() const { return C().normalForce[index_]; }
  // Unit normal from the first element towards the second, global frame.
  Geom::Vector GetNormal() const { return Geom::Vector(C().normal.Get(index_)); }
  // Force on the first element (the second receives the opposite).
  Geom::Vector GetForceOnFirst() const { return GetNormal() * -GetNormalForce(); }

private:
  const ContactArrays& C() const { return domain_->Contacts(); }
  DiscreteDomain* domain_;
  std::uint32_t index_;
};

} // namespace DEM
