// ComputeElasticProperties (ComputeElasticProperties3D): the macroscopic Young's modulus and
// Poisson's ratio of a quasi-static tension test (thesis §3.4.1), run in <PostProcessing>:
//
//   E_M = (F / S0) (L0 / dL)              (eq 3.11),  S0 = pi R0^2
//   nu_M = -(dR / R0) (L0 / dL)           (eq 3.12)
//
// L, R are the equivalent cylinder (DEM::EquivalentCylinder, eqs 3.8-3.9 with GAP-9) of the
// current positions, L0, R0 that of the reference positions. F is the total force of the load
// (the first <Load>, or LoadId) at the end of the run, projected on the outward X direction of
// the face it pulls (+X for a face beyond the middle of the sample, -X otherwise), so tension
// is positive whichever face carries the load. Results: young_modulus, poisson_ratio, L0, R0,
// dL, dR, force.

#include "PlugInSupport.hpp"
#include "TensionTest.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/EquivalentCylinder.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/TensionElasticity.hpp"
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
    {"RadiusSet", "string", "radius", "", "element set of the lateral surface"},
};

class ComputeElasticProperties final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    loadId_ = ReadString(element, attributeSpecs, "LoadId");
    reactionId_ = ReadString(element, attributeSpecs, "ReactionId");
    minSet_ = ReadString(element, attributeSpecs, "MinSet");
    maxSet_ = ReadString(element, attributeSpecs, "MaxSet");
    radiusSet_ = ReadString(element, attributeSpecs, "RadiusSet");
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
  }

  void ElementsRemoved(DEM::ComputeProblem&) override {
    throw CannotFollowRemoval("ComputeElasticProperties", "its tension test keeps its faces");
  }

private:
  std::string loadId_, reactionId_, minSet_, maxSet_, radiusSet_;
  std::optional<TensionTest> test_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ComputeElasticProperties, "ComputeElasticProperties",
                       ({"ComputeElasticProperties3D"}),
                       "Macroscopic E and nu of a quasi-static tension test from the equivalent "
                       "cylinder (thesis §3.4.1, eqs 3.11-3.12)", (attributeSpecs))

} // namespace Plugins
