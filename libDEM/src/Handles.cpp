#include "GranOO/DEM/BeamBond.hpp"
#include "GranOO/DEM/Bond.hpp"
#include "GranOO/DEM/DiscreteElement.hpp"
#include "GranOO/DEM/SpringBond.hpp"
#include "GranOO/Util/Error.hpp"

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
  if (element != GetFirst() && element != GetSecond())
    throw Util::Error("GetOtherElement: element " + std::to_string(element) +
                      " is not an end of bond " + std::to_string(index_) + " (" +
                      std::to_string(GetFirst()) + " - " + std::to_string(GetSecond()) + ")");
  return element == GetFirst() ? GetSecond() : GetFirst();
}

Geom::Point Bond::GetBrokenPosition() const { return Geom::Point(B().brokenPosition.Get(index_)); }

namespace {

// The law of a bond as class Law, or a contract failure naming what it is.
template <class Law> const Law* LawOf(const DiscreteDomain& domain, std::uint32_t index,
                                      const char* what) {
  const BondArrays& b = domain.Bonds(); // index checked by Bond
  const Law* law = b.law[index] == BondLawTable::Plain
                       ? nullptr
                       : dynamic_cast<const Law*>(&b.laws.Get(b.law[index]));
  if (law == nullptr)
    throw Util::Error("bond " + std::to_string(index) + " carries the " + b.LawName(index) +
                      " law: " + what);
  return law;
}

} // namespace

BeamBond::BeamBond(DiscreteDomain& domain, std::uint32_t index)
    : Bond(domain, index), law_(LawOf<BeamLaw>(domain, index, "the bond is not a beam")) {}

SpringBond::SpringBond(DiscreteDomain& domain, std::uint32_t index)
    : Bond(domain, index), law_(LawOf<SpringLaw>(domain, index, "the bond is not a spring")) {}

} // namespace DEM
