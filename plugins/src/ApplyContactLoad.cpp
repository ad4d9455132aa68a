// ApplyContactLoad: detects the contacts between elements not tied by an intact bond (crack
// closure included) with an O(N) cell grid and applies the normal repulsion of a registered
// contact law (DEM::ContactUpdate, DEM::ContactLaw), with an optional normal viscous damping.
// Place it with the force plugins (after ResetLoad).

#include "PlugInSupport.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/LawParameters.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <memory>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Law", "string", "Hertz", "",
     "contact law (granoo plugins lists them); its own attributes are accepted too"},
    {"Damping", "double", "0", "N s/m", "normal viscous damping coefficient (>= 0)"},
};

const DEM::ContactLawFactory::Entry& LawOf(const Util::XmlElement& element) {
  return DEM::ContactLawFactory::Instance().Get(ReadString(element, attributeSpecs, "Law"),
                                                element.Where("Law"));
}

class ApplyContactLoad final : public DEM::PlugIn {
public:
  std::vector<Util::AttributeSpec> ExtraAttributes(const Util::XmlElement& element) const override {
    return LawOf(element).attributes;
  }

  void ReadXml(const Util::XmlElement& element) override {
    const DEM::ContactLawFactory::Entry& law = LawOf(element);
    const double damping = ReadDouble(element, attributeSpecs, "Damping");
    Require(damping >= 0., element, "Damping", "Damping cannot be negative, not " + Text(damping),
            "in N s/m; 0 for none");
    const std::unique_ptr<DEM::ContactLaw> check = law.creator();
    const std::vector<double> parameters = DEM::ReadLawParameters(
        element, law.attributes, [&](const std::vector<double>& p) { check->CheckParameters(p); });
    update_ = std::make_unique<DEM::ContactUpdate>(law.name, parameters, damping);
  }

  void Run(DEM::ComputeProblem& problem) override { update_->Apply(problem.Domain()); }

private:
  std::unique_ptr<DEM::ContactUpdate> update_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyContactLoad, "ApplyContactLoad", ({"ApplyContactLoad3D"}),
                       "Detects contacts between unbonded elements (cell grid) and applies the "
                       "normal repulsion of a contact law (Law, with that law's attributes)",
                       (attributeSpecs))

} // namespace Plugins
