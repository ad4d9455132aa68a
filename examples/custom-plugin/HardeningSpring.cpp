// HardeningSpring: a user bond law. An axial spring along the chord that stiffens as it
// stretches:
//
//   N = k s (1 + h s^2),   s = L - L0 (tension positive),   U = k s^2 / 2 + k h s^4 / 4
//
// (k = Stiffness in N/m, h = Hardening in 1/m^2; h = 0 is the linear spring). It applies no
// torque and never breaks. Registering it with GRANOO_REGISTER_BOND_LAW also registers the
// plugin ConvertBondToHardeningSpring, whose attributes are Bond3DSet and the law's own:
//
//   <PlugIn Id="ConvertBondToHardeningSpring" Stiffness="1000" Hardening="1e14"/>
//
// A law owns its parameter columns (one value per bond of the domain; GranOO keeps them in step
// with the bonds and saves them in .gdd files by name), its pass over the bonds (Compute), its
// exact form (Evaluate: the static solver differentiates it) and its stiffness for the stable
// time step. Written against the public headers only, as any user law.

#include "GranOO/DEM/BondArrays.hpp"
#include "GranOO/DEM/BondLaw.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

// Parameters, in this order (all doubles): name, type, default (std::nullopt: required), unit,
// one-line description.
const std::vector<Util::AttributeSpec> attributes = {
    {"Stiffness", "double", std::nullopt, "N/m", "stiffness k at rest (> 0)"},
    {"Hardening", "double", "0", "1/m^2", "hardening h: N = k s (1 + h s^2) (>= 0)"},
};

class HardeningSpring final : public DEM::BondLawBase<HardeningSpring> {
public:
  enum ColumnId { Stiffness, Hardening };

  // The column names, as the .gdd file stores them.
  HardeningSpring() : BondLawBase<HardeningSpring>({"stiffness", "hardening"}) {}

  void CheckParameters(const std::vector<double>& p) const override {
    if (!(p[Stiffness] > 0.))
      throw ParameterError("Stiffness", "the stiffness must be positive", "Stiffness is in N/m");
    if (!(p[Hardening] >= 0.))
      throw ParameterError("Hardening", "the hardening cannot be negative",
                           "0 gives the linear spring");
  }

  void Assign(const DEM::ElementArrays&, DEM::BondArrays& b, std::uint32_t i,
              const std::vector<double>& p) override {
    Column(Stiffness)[i] = p[Stiffness];
    Column(Hardening)[i] = p[Hardening];
    b.stressRatio[i] = 0.; // never breaks
  }

  // The law's own bonds of [begin, end): this law's id in pass.law; write only their slots.
  void Compute(const DEM::BondPass& pass, long begin, long end,
               DEM::BondEnergy& energy) override {
    const DEM::ElementArrays& e = pass.elements;
    DEM::BondArrays& b = pass.bonds;
    for (long l = begin; l < end; ++l) {
      const auto i = static_cast<std::uint32_t>(l);
      if (b.law[i] != pass.law || b.broken[i]) continue;
      const Eigen::Vector3d p1 = e.position.Get(b.first[i]), p2 = e.position.Get(b.second[i]);
      const DEM::BondResponse r = Evaluate(b, i, p1, {}, p2, {});
      b.force1.Set(i, r.force1);
      b.torque1.Set(i, r.torque1); // zero: the law applies no torque
      b.torque2.Set(i, r.torque2);
      b.axialForce[i] = r.axialForce;
      if (pass.energy) {
        const double s = (p2 - p1).norm() - b.restLength[i], k = Column(Stiffness)[i];
        energy.spring += 0.5 * k * s * s + 0.25 * k * Column(Hardening)[i] * s * s * s * s;
      }
    }
  }

  DEM::BondResponse Evaluate(const DEM::BondArrays& b, std::uint32_t i, const Eigen::Vector3d& p1,
                             const Eigen::Quaterniond&, const Eigen::Vector3d& p2,
                             const Eigen::Quaterniond&) const override {
    const Eigen::Vector3d d = p2 - p1;
    const double length = d.norm(), s = length - b.restLength[i];
    DEM::BondResponse r;
    r.axialForce = Column(Stiffness)[i] * s * (1. + Column(Hardening)[i] * s * s);
    r.force1 = (r.axialForce / length) * d; // tension pulls element 1 towards element 2
    return r;
  }

  // The stiffness at rest: the time step is chosen before anything stretches; keep the
  // stretches small against 1/sqrt(h), or lower the time-step ratio.
  DEM::BondStiffness StableStiffness(const DEM::BondArrays&, std::uint32_t i) const override {
    return {Column(Stiffness)[i], 0.};
  }
};

} // namespace

GRANOO_REGISTER_BOND_LAW(HardeningSpring, "HardeningSpring", ({}),
                         "Axial spring stiffening with its stretch, N = k s (1 + h s^2)",
                         (attributes))
