// ApplyContactLoad: detects the contacts between elements not tied by an intact bond (crack
// closure included) with an O(N) cell grid and applies the normal repulsion (DEM::ContactUpdate):
// a Hertz law (1/E* = (1 - nu^2)/E twice, the GAP-1 correction) or a linear spring, with an
// optional normal viscous damping. Place it with the force plugins (after ResetLoad).

#include "PlugInSupport.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/PlugIn.hpp"

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Law", "string", "Hertz", "", "normal law: Hertz or LinearSpring"},
    {"YoungModulus", "double", "0", "Pa", "Hertz: Young's modulus of the elements (> 0)"},
    {"PoissonRatio", "double", "0.17", "", "Hertz: Poisson's ratio of the elements, in (-1, 0.5]"},
    {"Stiffness", "double", "0", "N/m", "LinearSpring: normal stiffness (> 0)"},
    {"Damping", "double", "0", "N s/m", "normal viscous damping coefficient (>= 0)"},
};

class ApplyContactLoad final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    const std::string law = ReadString(element, attributeSpecs, "Law");
    Require(law == "Hertz" || law == "LinearSpring", element, "Law",
            "unknown contact law '" + law + "'", "Law is Hertz or LinearSpring");
    law_.kind = law == "Hertz" ? DEM::ContactKind::Hertz : DEM::ContactKind::LinearSpring;
    law_.youngModulus = ReadDouble(element, attributeSpecs, "YoungModulus");
    law_.poissonRatio = ReadDouble(element, attributeSpecs, "PoissonRatio");
    law_.stiffness = ReadDouble(element, attributeSpecs, "Stiffness");
    law_.damping = ReadDouble(element, attributeSpecs, "Damping");
    if (law_.kind == DEM::ContactKind::Hertz) {
      Require(law_.youngModulus > 0., element, "YoungModulus",
              "the Hertz law needs a positive YoungModulus, not " + Text(law_.youngModulus),
              "give the elements' material modulus in Pa, e.g. 72.5e9 for silica");
      Require(law_.poissonRatio > -1. && law_.poissonRatio <= 0.5, element, "PoissonRatio",
              "PoissonRatio must lie in (-1, 0.5], not " + Text(law_.poissonRatio), "e.g. 0.17");
    } else {
      Require(law_.stiffness > 0., element, "Stiffness",
              "the LinearSpring law needs a positive Stiffness, not " + Text(law_.stiffness),
              "normal stiffness in N/m");
    }
    Require(law_.damping >= 0., element, "Damping",
            "Damping cannot be negative, not " + Text(law_.damping), "in N s/m; 0 for none");
  }

  void Run(DEM::ComputeProblem& problem) override { update_.Apply(problem.Domain(), law_); }

private:
  DEM::ContactUpdate::Law law_;
  DEM::ContactUpdate update_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyContactLoad, "ApplyContactLoad", ({"ApplyContactLoad3D"}),
                       "Detects contacts between unbonded elements (cell grid) and applies the "
                       "Hertz or linear-spring normal repulsion",
                       (attributeSpecs))

} // namespace Plugins
