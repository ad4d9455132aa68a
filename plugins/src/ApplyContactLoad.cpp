// ApplyContactLoad: detects the contacts between elements not tied by an intact bond (crack
// closure included) with an O(N) cell grid and applies the normal repulsion of a registered
// contact law (DEM::ContactUpdate, DEM::ContactLaw), with the optional viscous damping of
// eq 4.8.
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
    {"DampingRatio", "double", "0", "",
     "damping ratio alpha of eq 4.8, c = 2 alpha sqrt(K* m1 m2 / (m1 + m2)) (thesis: 0.1), in "
     "[0, 1)"},
    {"LimitForce", "bool", "no", "",
     "never let the damped force attract (the restitution then exceeds "
     "exp(-pi alpha / sqrt(1 - alpha^2)))"},
    {"ProgressiveRupture", "bool", "yes", "",
     "a beam broken while its spheres overlap leaves a spring of zero force until they part "
     "(thesis Fig 4.7)"},
    {"Skin", "double", "0.2", "",
     "Verlet skin as a fraction of the mean radius: the pair list is rebuilt once an element "
     "has moved half of it (> 0)"},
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
    const double damping = ReadDouble(element, attributeSpecs, "DampingRatio");
    Require(damping >= 0. && damping < 1., element, "DampingRatio",
            "DampingRatio must lie in [0, 1), not " + Text(damping),
            "a fraction of the critical damping; 0 for none");
    const std::unique_ptr<DEM::ContactLaw> check = law.creator();
    const std::vector<double> parameters = DEM::ReadLawParameters(
        element, law.attributes, [&](const std::vector<double>& p) { check->CheckParameters(p); });
    DEM::ContactUpdate::Options options;
    options.dampingRatio = damping;
    options.limitForce = ReadBool(element, attributeSpecs, "LimitForce");
    options.progressiveRupture = ReadBool(element, attributeSpecs, "ProgressiveRupture");
    options.skin = ReadDouble(element, attributeSpecs, "Skin");
    Require(options.skin > 0., element, "Skin", "Skin must be positive, not " + Text(options.skin),
            "a fraction of the mean radius, e.g. 0.2");
    update_ = std::make_unique<DEM::ContactUpdate>(law.name, parameters, options);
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
