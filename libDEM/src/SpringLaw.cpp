#include "GranOO/DEM/SpringLaw.hpp"

#include "GranOO/DEM/BondArrays.hpp"
#include "GranOO/Util/StringConversion.hpp"

namespace DEM {

namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Stiffness", "double", std::nullopt, "N/m", "axial stiffness k of each spring (> 0)"},
};

} // namespace

GRANOO_REGISTER_BOND_LAW(SpringLaw, "Spring", ({"ConvertBondToSpring3D"}),
                         "Linear axial spring k (L - L0) along the chord", (attributeSpecs))

SpringLaw::SpringLaw() : BondLawBase<SpringLaw>({"stiffness"}) {}

void SpringLaw::CheckParameters(const std::vector<double>& p) const {
  if (!(p[0] > 0.))
    throw ParameterError("Stiffness",
                         "the spring stiffness must be positive, not " +
                             Util::StringConversion::ToText(p[0]),
                         "Stiffness is in N/m");
}

void SpringLaw::Assign(const ElementArrays&, BondArrays& b, std::uint32_t i,
                       const std::vector<double>& p) {
  Column(Stiffness)[i] = p[0];
  b.stressRatio[i] = 0.; // never breaks
}

void SpringLaw::Compute(const BondPass& pass, long begin, long end, BondEnergy& energy) {
  const ElementArrays& e = pass.elements;
  BondArrays& b = pass.bonds;
  for (long l = begin; l < end; ++l) {
    const auto i = static_cast<std::uint32_t>(l);
    if (b.law[i] != pass.law || b.broken[i]) continue;
    const std::uint32_t i1 = b.first[i], i2 = b.second[i];
    const Eigen::Vector3d p1 = e.position.Get(i1);
    const BondResponse r = Evaluate(b, i, p1, e.orientation.Get(i1), p1 + e.Separation(i1, i2),
                                    e.orientation.Get(i2));
    b.force1.Set(i, r.force1);
    b.torque1.Set(i, r.torque1);
    b.torque2.Set(i, r.torque2);
    b.axialForce[i] = r.axialForce;
    if (pass.energy) energy.spring += 0.5 * r.axialForce * r.axialForce / Column(Stiffness)[i];
  }
}

BondResponse SpringLaw::Evaluate(const BondArrays& b, std::uint32_t i, const Eigen::Vector3d& p1,
                                 const Eigen::Quaterniond&, const Eigen::Vector3d& p2,
                                 const Eigen::Quaterniond&) const {
  const Eigen::Vector3d d = p2 - p1;
  const double length = d.norm();
  const double force = Column(Stiffness)[i] * (length - b.restLength[i]);
  BondResponse r;
  r.force1 = (force / length) * d;
  r.axialForce = force;
  return r;
}

} // namespace DEM
