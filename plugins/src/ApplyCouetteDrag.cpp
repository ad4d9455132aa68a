// ApplyCouetteDrag: the viscous drag of the lapping fluid, a plane Couette flow driven by the
// tool (thesis §4.3.3, eqs 4.9-4.12; DEM::CouetteDrag), on the elements of a set (in the
// thesis, the wear particles: the abrasives are driven kinematically and the drag on the
// abraded surface is neglected). The film runs from the tool plane to FilmThickness above it,
// or to the mean height of the centres of SurfaceSet (the abraded surface, thesis Fig 4.8).
// Place it with the force plugins (after ResetLoad).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/CouetteDrag.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <cmath>
#include <utility>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Set", "string", std::nullopt, "", "Id of the element set the fluid acts on (e.g. Wear)"},
    {"Tool", "string", std::nullopt, "", "Id of the set holding the tool plane (CreatePlane)"},
    {"Viscosity", "double", std::nullopt, "Pa s", "dynamic viscosity eta of the fluid (> 0)"},
    {"FilmThickness", "double", "0", "m",
     "thickness e_f of the film (> 0); 0: the mean height of SurfaceSet above the tool"},
    {"SurfaceSet", "string", "", "",
     "Id of the set whose mean height above the tool is e_f, recomputed every step"},
    {"ForceCoefficient", "double", "8", "", "c_f of f = c_f pi eta R dv: 8 (eq 4.9) or 6 (Stokes)"},
    {"TorqueCoefficient", "double", "8", "", "c_m of m = c_m pi eta R^3 dw (eq 4.10)"},
    {"VorticityFactor", "double", "1", "",
     "k of w_f = k v_t / e_f: 1 the thesis's eq 4.12, 0.5 a fluid element's rotation"},
};

class ApplyCouetteDrag final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    setId_ = ReadString(element, attributeSpecs, "Set");
    toolId_ = ReadString(element, attributeSpecs, "Tool");
    surfaceId_ = ReadString(element, attributeSpecs, "SurfaceSet");
    film_ = ReadDouble(element, attributeSpecs, "FilmThickness");
    options_.viscosity = ReadDouble(element, attributeSpecs, "Viscosity");
    options_.forceCoefficient = ReadDouble(element, attributeSpecs, "ForceCoefficient");
    options_.torqueCoefficient = ReadDouble(element, attributeSpecs, "TorqueCoefficient");
    options_.vorticityFactor = ReadDouble(element, attributeSpecs, "VorticityFactor");
    where_ = element.Where("Tool");
    Require(options_.viscosity > 0. && std::isfinite(options_.viscosity), element, "Viscosity",
            "Viscosity must be positive, not " + Text(options_.viscosity),
            "in Pa s; water: 1e-3");
    Require(film_ >= 0. && std::isfinite(film_), element, "FilmThickness",
            "FilmThickness must be positive (or 0 with SurfaceSet), not " + Text(film_), "in m");
    Require((film_ > 0.) != !surfaceId_.empty(), element, "FilmThickness",
            "give either FilmThickness or SurfaceSet",
            "FilmThickness=\"2e-5\" for a fixed film, or SurfaceSet=\"AbradedSurface\"");
    for (const auto& [name, value] : {std::pair{"ForceCoefficient", options_.forceCoefficient},
                                      {"TorqueCoefficient", options_.torqueCoefficient},
                                      {"VorticityFactor", options_.vorticityFactor}})
      Require(value >= 0., element, name, std::string(name) + " must not be negative",
              "see its default");
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    const std::vector<std::uint32_t> tool = ElementIndices(domain, toolId_);
    if (tool.size() != 1 || !domain.Elements().IsPlane(tool[0]))
      throw Util::Error("the set '" + toolId_ + "' must hold exactly one plane element", where_,
                        "create the tool with CreatePlane Set=\"" + toolId_ + "\"");
    DEM::CouetteDrag::Apply(domain, ElementIndices(domain, setId_), tool[0],
                            surfaceId_.empty() ? film_ : MeanHeight(domain, tool[0]), options_);
  }

private:
  // The mean height of SurfaceSet's centres above the tool plane.
  double MeanHeight(const DEM::DiscreteDomain& domain, std::uint32_t tool) const {
    const DEM::ElementArrays& e = domain.Elements();
    const std::vector<std::uint32_t> surface = ElementIndices(domain, surfaceId_);
    if (surface.empty())
      throw Util::Error("the surface set '" + surfaceId_ + "' is empty", where_,
                        "the film thickness is the mean height of its elements");
    double sum = 0.;
    for (const std::uint32_t i : surface)
      sum += (e.position.Get(i) - e.position.Get(tool)).dot(e.PlaneNormal(tool));
    return sum / static_cast<double>(surface.size());
  }

  std::string setId_, toolId_, surfaceId_;
  double film_ = 0.;
  DEM::CouetteDragOptions options_;
  Util::SourceLocation where_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyCouetteDrag, "ApplyCouetteDrag", ({}),
                       "Viscous drag of the Couette flow that the tool plane drives in the fluid "
                       "film (thesis eqs 4.9-4.12) on the elements of a set",
                       (attributeSpecs))

} // namespace Plugins
