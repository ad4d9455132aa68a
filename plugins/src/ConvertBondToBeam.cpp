// ConvertBondToBeam (ConvertBondToBeam3D): gives every bond of a set the Euler-Bernoulli beam
// law (SPEC §3.9 B.3, §4.2).

#include "PlugInSupport.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

namespace Plugins {
namespace {

// FailureStress 0 (the default) means "never breaks": it is the core's convention
// (BondUpdate only tests beams whose failure stress is positive), and a literal "inf" is not a
// number to the input reader.
const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Bond3DSet", "string", "Global", "", "Id of the bond set to convert"},
    {"YoungModulus", "double", std::nullopt, "Pa", "beam Young's modulus E_mu (> 0)"},
    {"RadiusRatio", "double", std::nullopt, "",
     "dimensionless beam radius r_mu / ((r1 + r2)/2), SPEC eq 3.5 (> 0)"},
    {"PoissonRatio", "double", std::nullopt, "",
     "beam Poisson's ratio nu_mu in (-1, 0.5]; it only enters G = E/(2(1+nu)), eq 3.13"},
    {"FailureStress", "double", "0", "Pa",
     "failure threshold sigma_mu_f on the maximum principal stress (eqs 3.21-3.23); "
     "0 = the beams never break"},
};

class ConvertBondToBeam final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    setId_ = ReadString(element, attributeSpecs, "Bond3DSet");
    youngModulus_ = ReadDouble(element, attributeSpecs, "YoungModulus");
    radiusRatio_ = ReadDouble(element, attributeSpecs, "RadiusRatio");
    poissonRatio_ = ReadDouble(element, attributeSpecs, "PoissonRatio");
    failureStress_ = ReadDouble(element, attributeSpecs, "FailureStress");
    Require(youngModulus_ > 0., element, "YoungModulus",
            "the Young's modulus must be positive, not " + Text(youngModulus_),
            "YoungModulus is in Pa: the calibrated silica beams use 269.5e9 (SPEC §6.2)");
    Require(radiusRatio_ > 0., element, "RadiusRatio",
            "the radius ratio must be positive, not " + Text(radiusRatio_),
            "RadiusRatio is the beam radius over the mean radius of its two elements; "
            "silica uses 0.68 (SPEC eq 3.5)");
    // 0.5 is allowed: the thesis's parametric study runs nu_mu = 0.5 (SPEC Table 3.1) and a
    // beam's G stays finite there; nu <= -1 would make G infinite or negative.
    Require(poissonRatio_ > -1. && poissonRatio_ <= 0.5, element, "PoissonRatio",
            "the Poisson's ratio must lie in (-1, 0.5], not " + Text(poissonRatio_),
            "the thesis fixes nu_mu = 0.3 (SPEC §6.2)");
    Require(failureStress_ >= 0., element, "FailureStress",
            "the failure stress cannot be negative, not " + Text(failureStress_),
            "FailureStress is in Pa (silica: 292e6, SPEC §6.7); 0 makes the beams unbreakable");
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::BondSet bonds = domain.GetBondSet(setId_);
    for (std::uint32_t bond : bonds)
      domain.MakeBeam(bond, youngModulus_, poissonRatio_, radiusRatio_, failureStress_);
    if (bonds.Empty())
      Util::Log(Util::Logger::Level::Warning)
          << "ConvertBondToBeam: bond set '" << setId_ << "' is empty, nothing converted";
    else if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info)
          << "ConvertBondToBeam: " << bonds.Size() << " bonds of '" << setId_
          << "' are beams (E = " << Text(youngModulus_) << " Pa, r~ = " << Text(radiusRatio_)
          << ", nu = " << Text(poissonRatio_) << ", sigma_f = "
          << (failureStress_ > 0. ? Text(failureStress_) + " Pa" : std::string("unbreakable"))
          << ")";
  }

private:
  std::string setId_;
  double youngModulus_ = 0., radiusRatio_ = 0., poissonRatio_ = 0., failureStress_ = 0.;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ConvertBondToBeam, "ConvertBondToBeam", ({"ConvertBondToBeam3D"}),
                       "Gives every bond of a set the Euler-Bernoulli beam law (SPEC §4)",
                       (attributeSpecs))

} // namespace Plugins
