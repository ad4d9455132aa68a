// SetMaterial: gives the elements of a set an elastic material (Young's modulus, Poisson's
// ratio, density), by name. The spheres take its density (hence mass and inertia); the contact
// laws told to read the elements' materials (Hertz or Continuous without YoungModulus) take
// E and nu from it, so that two bodies of different materials meet with the E* of thesis
// eq 4.6 (standard form, docs/decisions.md).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Set", "string", "Global", "", "Id of the element set"},
    {"Name", "string", std::nullopt, "", "name of the material (one name, one set of values)"},
    {"YoungModulus", "double", std::nullopt, "Pa", "Young's modulus of the material (> 0)"},
    {"PoissonRatio", "double", std::nullopt, "", "Poisson's ratio, in (-1, 0.5]"},
    {"Density", "double", std::nullopt, "kg/m^3", "density (> 0)"},
};

class SetMaterial final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    setId_ = ReadString(element, attributeSpecs, "Set");
    material_.name = ReadString(element, attributeSpecs, "Name");
    material_.youngModulus = ReadDouble(element, attributeSpecs, "YoungModulus");
    material_.poissonRatio = ReadDouble(element, attributeSpecs, "PoissonRatio");
    material_.density = ReadDouble(element, attributeSpecs, "Density");
    Require(!material_.name.empty(), element, "Name", "the material needs a name", "e.g. Silica");
    Require(material_.youngModulus > 0. && std::isfinite(material_.youngModulus), element,
            "YoungModulus", "YoungModulus must be positive, not " + Text(material_.youngModulus),
            "in Pa, e.g. 72.5e9 for silica");
    Require(material_.poissonRatio > -1. && material_.poissonRatio <= 0.5, element,
            "PoissonRatio", "PoissonRatio must lie in (-1, 0.5], not " +
                                Text(material_.poissonRatio),
            "e.g. 0.17 for silica");
    Require(material_.density > 0. && std::isfinite(material_.density), element, "Density",
            "Density must be positive, not " + Text(material_.density),
            "in kg/m^3, e.g. 2200 for silica");
    where_ = element.Where("Name");
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::ElementSet set = domain.GetElementSet(setId_);
    std::uint16_t id = 0;
    try {
      id = domain.AddMaterial(material_);
    } catch (const Util::Error& e) {
      throw Util::Error(e.Message(), where_, e.Hint());
    }
    for (std::uint32_t i : set) domain.SetMaterial(i, id);
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info) << "SetMaterial: " << set.Size() << " elements of '"
                                           << setId_ << "' are " << material_.name;
  }

private:
  std::string setId_;
  DEM::Material material_;
  Util::SourceLocation where_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(SetMaterial, "SetMaterial", ({}),
                       "Gives the elements of a set a named material (E, nu, density): their "
                       "mass follows, and the contact laws can read E and nu from it",
                       (attributeSpecs))

} // namespace Plugins
