// ComputeElasticProperties (ComputeElasticProperties3D): the macroscopic Young's modulus and
// Poisson's ratio of a quasi-static tension test (thesis §3.4.1), run in <PostProcessing>:
//
//   E_M = (F / S0) (L0 / dL)              (eq 3.11),  cylinder: S0 = pi R0^2
//   nu_M = -(dR / R0) (L0 / dL)           (eq 3.12)
//
// L, R are the equivalent specimen (DEM::TensionSpecimen: a cylinder by eqs 3.8-3.9 with
// GAP-9, or a box with the sets xMin ... zMax, R half its mean lateral size) of the current
// positions, L0, R0 that of the reference positions. F is the total force of the load
// (the first <Load>, or LoadId) at the end of the run, projected on the outward X direction of
// the face it pulls (+X for a face beyond the middle of the sample, -X otherwise), so tension
// is positive whichever face carries the load. Results: young_modulus, poisson_ratio, L0, R0,
// dL, dR, force; and the same moduli measured in the middle of the sample as an extensometer
// does, away from the supports (DEM::GaugeSection, docs/decisions.md "Gauge section"):
// gauge_young_modulus = F / (S0 eps_a), gauge_poisson_ratio = -eps_r / eps_a, gauge_length,
// gauge_axial_strain, gauge_lateral_strain.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "TensionTest.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/EquivalentCylinder.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/TensionElasticity.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/Logger.hpp"

#include <optional>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"LoadId", "string", "", "", "Id of the <Load> whose total force is F (default: the first)"},
    {"ReactionId", "string", "", "",
     "Id of the <BoundaryCondition> whose support reaction is F instead (displacement control)"},
    {"MinSet", "string", "xMin", "", "element set of the xMin end face"},
    {"MaxSet", "string", "xMax", "", "element set of the xMax end face"},
    {"RadiusSet", "string", "radius", "",
     "element set of the lateral surface of a cylinder (a box has yMin, yMax, zMin, zMax)"},
    {"GaugeFraction", "double", "0.5", "",
     "extensometer length over L0: slabs at -/+ GaugeFraction L0 / 2 from the middle, in (0, 1)"},
    {"LateralFraction", "double", "0.3", "",
     "length of the middle part whose radial displacements give the lateral strain, over L0, "
     "in (0, 1]"},
    {"SlabThickness", "double", "2", "",
     "thickness of each extensometer slab and lateral slice, in mean element diameters (> 0)"},
};

class ComputeElasticProperties final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    loadId_ = ReadString(element, attributeSpecs, "LoadId");
    reactionId_ = ReadString(element, attributeSpecs, "ReactionId");
    minSet_ = ReadString(element, attributeSpecs, "MinSet");
    maxSet_ = ReadString(element, attributeSpecs, "MaxSet");
    radiusSet_ = ReadString(element, attributeSpecs, "RadiusSet");
    gauge_.gaugeFraction = ReadDouble(element, attributeSpecs, "GaugeFraction");
    Require(gauge_.gaugeFraction > 0. && gauge_.gaugeFraction < 1., element, "GaugeFraction",
            "the extensometer must lie inside the sample", "0.5 puts its slabs at -/+ L0/4");
    gauge_.lateralFraction = ReadDouble(element, attributeSpecs, "LateralFraction");
    Require(gauge_.lateralFraction > 0. && gauge_.lateralFraction <= 1., element,
            "LateralFraction", "the lateral gauge must lie inside the sample",
            "0.3 measures the middle 30 % of the length");
    gauge_.slabThickness = ReadDouble(element, attributeSpecs, "SlabThickness");
    Require(gauge_.slabThickness > 0., element, "SlabThickness",
            "a slab must be thicker than 0", "2 element diameters hold a few hundred elements");
  }

  void Init(DEM::ComputeProblem& problem) override {
    test_.emplace(problem, loadId_, reactionId_, TensionTest::Faces{minSet_, maxSet_, radiusSet_});
  }

  void Run(DEM::ComputeProblem& problem) override {
    double force = 0.;
    const DEM::TensionElasticity t = test_->Measure(problem, problem.Domain(), &force);
    const double youngModulus = t.youngModulus, poissonRatio = t.poissonRatio;
    const double l0 = t.l0, r0 = t.r0, dl = t.dl, dr = t.dr;
    if (dl == 0.)
      Util::Log(Util::Logger::Level::Warning)
          << "ComputeElasticProperties: the sample did not lengthen (dL = 0): E and nu are "
             "undefined; did the Processing sequence run and the load act?";
    problem.SetResult("young_modulus", youngModulus);
    problem.SetResult("poisson_ratio", poissonRatio);
    problem.SetResult("L0", l0);
    problem.SetResult("R0", r0);
    problem.SetResult("dL", dl);
    problem.SetResult("dR", dr);
    problem.SetResult("force", force);
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info)
          << "ComputeElasticProperties: L0 = " << Text(l0) << " m, R0 = " << Text(r0)
          << " m, dL = " << Text(dl) << " m, dR = " << Text(dr) << " m, F = " << Text(force)
          << " N: E_M = " << Text(youngModulus) << " Pa, nu_M = " << Text(poissonRatio);
    MeasureGauge(problem, force);
  }

  void ElementsRemoved(DEM::ComputeProblem&) override {
    throw CannotFollowRemoval("ComputeElasticProperties", "its tension test keeps its faces");
  }

private:
  // The gauge-section results, or a warning where the sample is too short for the slabs.
  void MeasureGauge(DEM::ComputeProblem& problem, double force) const {
    DEM::GaugeSection g;
    try {
      g = test_->Gauge(problem.Domain(), gauge_);
    } catch (const Util::Error& error) {
      Util::Log(Util::Logger::Level::Warning)
          << "ComputeElasticProperties: no gauge-section figures: " << error.what();
      return;
    }
    const double young = g.YoungModulus(force, test_->Reference(problem.Domain()).area);
    const double poisson = g.PoissonRatio();
    problem.SetResult("gauge_young_modulus", young);
    problem.SetResult("gauge_poisson_ratio", poisson);
    problem.SetResult("gauge_length", g.gaugeLength);
    problem.SetResult("gauge_axial_strain", g.axialStrain);
    problem.SetResult("gauge_lateral_strain", g.lateralStrain);
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info)
          << "ComputeElasticProperties: gauge section of " << Text(g.gaugeLength)
          << " m: E_M = " << Text(young) << " Pa, nu_M = " << Text(poisson);
  }

  std::string loadId_, reactionId_, minSet_, maxSet_, radiusSet_;
  DEM::GaugeSection::Options gauge_;
  std::optional<TensionTest> test_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ComputeElasticProperties, "ComputeElasticProperties",
                       ({"ComputeElasticProperties3D"}),
                       "Macroscopic E and nu of a quasi-static tension test from the equivalent "
                       "cylinder (thesis §3.4.1, eqs 3.11-3.12)", (attributeSpecs))

} // namespace Plugins
