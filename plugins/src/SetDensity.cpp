// SetDensity (SetDensity3D): sets the density of the spheres of a set; their mass
// (4/3 pi r^3 rho) and inertia (2/5 m r^2; docs/decisions.md, "Strain energy") follow.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Density", "double", std::nullopt, "kg/m^3", "density of the elements (> 0)"},
    {"Set", "string", "Global", "", "Id of the element set"},
};

class SetDensity final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    density_ = ReadDouble(element, attributeSpecs, "Density");
    setId_ = ReadString(element, attributeSpecs, "Set");
    Require(density_ > 0., element, "Density",
            "the density must be positive, not " + Text(density_),
            "Density is in kg/m^3 (silica: 2200; thesis §3.5 scales it for the compaction)");
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::ElementSet set = domain.GetElementSet(setId_);
    for (std::uint32_t i : set)
      if (!domain.Elements().IsPlane(i)) domain.SetDensity(i, density_); // planes: no mass
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info) << "SetDensity: " << set.Size() << " elements of '"
                                           << setId_ << "' at " << Text(density_) << " kg/m^3";
  }

private:
  double density_ = 0.;
  std::string setId_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(SetDensity, "SetDensity", ({"SetDensity3D"}),
                       "Sets the density (hence mass and inertia) of the elements of a set",
                       (attributeSpecs))

} // namespace Plugins
