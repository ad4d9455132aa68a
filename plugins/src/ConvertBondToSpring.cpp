// ConvertBondToSpring (ConvertBondToSpring3D): gives every bond of a set a linear axial spring,
// force k (L - L0) along the chord.

#include "PlugInSupport.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Bond3DSet", "string", "Global", "", "Id of the bond set to convert"},
    {"Stiffness", "double", std::nullopt, "N/m", "axial stiffness k of each spring (> 0)"},
};

class ConvertBondToSpring final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    setId_ = ReadString(element, attributeSpecs, "Bond3DSet");
    stiffness_ = ReadDouble(element, attributeSpecs, "Stiffness");
    Require(stiffness_ > 0., element, "Stiffness",
            "the spring stiffness must be positive, not " + Text(stiffness_),
            "Stiffness is in N/m");
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::BondSet bonds = domain.GetBondSet(setId_);
    for (std::uint32_t bond : bonds) domain.MakeSpring(bond, stiffness_);
    if (bonds.Empty())
      Util::Log(Util::Logger::Level::Warning)
          << "ConvertBondToSpring: bond set '" << setId_ << "' is empty, nothing converted";
    else if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info) << "ConvertBondToSpring: " << bonds.Size()
                                           << " bonds of '" << setId_ << "' are springs (k = "
                                           << Text(stiffness_) << " N/m)";
  }

private:
  std::string setId_;
  double stiffness_ = 0.;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ConvertBondToSpring, "ConvertBondToSpring", ({"ConvertBondToSpring3D"}),
                       "Gives every bond of a set a linear axial spring k (L - L0)",
                       (attributeSpecs))

} // namespace Plugins
