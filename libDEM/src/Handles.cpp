#include "GranOO/DEM/BeamBond.hpp"
#include "GranOO/DEM/Bond.hpp"
#include "GranOO/DEM/DiscreteElement.hpp"
#include "GranOO/DEM/SpringBond.hpp"
#include "GranOO/Util/Contract.hpp"

namespace DEM {

Geom::Quaternion DiscreteElement::GetOrientation() const {
  const Eigen::Quaterniond q = E().orientation.Get(index_);
  return Geom::Quaternion(q.w(), q.x(), q.y(), q.z());
}

void DiscreteElement::SetOrientation(const Geom::Quaternion& q) {
  E().orientation.Set(index_, q.GetEigen().normalized());
}

Geom::Vector DiscreteElement::GetDisplacement() const {
  return Geom::Vector(E().position.Get(index_) - E().initialPosition.Get(index_));
}

std::vector<std::uint32_t> DiscreteElement::GetBondList() const {
  const auto& adj = domain_->GetAdjacency();
  return {adj.bond.begin() + adj.start[index_], adj.bond.begin() + adj.start[index_ + 1]};
}

std::uint32_t Bond::GetOtherElement(std::uint32_t element) const {
  GRANOO_REQUIRE(element == GetFirst() || element == GetSecond(),
                 "the element is not an end of this bond");
  return element == GetFirst() ? GetSecond() : GetFirst();
}

Geom::Point Bond::GetBrokenPosition() const { return Geom::Point(B().brokenPosition.Get(index_)); }

BeamBond::BeamBond(DiscreteDomain& domain, std::uint32_t index) : Bond(domain, index) {
  GRANOO_REQUIRE(GetKind() == BondKind::Beam, "the bond is not a beam");
}

BeamStiffness BeamBond::GetStiffness() const {
  return BeamStiffness::From(GetYoungModulus(), GetPoissonRatio(), GetRadius(), GetRestLength(),
                             GetFailureStress());
}

BeamRest BeamBond::GetRest() const {
  return {B().axis1.Get(index_), B().axis2.Get(index_), B().reference1.Get(index_),
          B().reference2.Get(index_), GetRestLength()};
}

SpringBond::SpringBond(DiscreteDomain& domain, std::uint32_t index) : Bond(domain, index) {
  GRANOO_REQUIRE(GetKind() == BondKind::Spring, "the bond is not a spring");
}

std::string ToString(BondKind kind) {
  switch (kind) {
  case BondKind::Plain: return "Plain";
  case BondKind::Beam: return "Beam";
  case BondKind::Spring: return "Spring";
  }
  return "Unknown";
}

} // namespace DEM
