#include "TensionTest.hpp"

#include "PlugInSupport.hpp"

#include "GranOO/DEM/EquivalentCylinder.hpp"
#include "GranOO/Util/Error.hpp"

namespace Plugins {

TensionTest::TensionTest(DEM::ComputeProblem& problem, const std::string& loadId,
                         const std::string& reactionId, const Faces& faces)
    : faces_(faces) {
  std::string set;
  if (reactionId.empty()) {
    FindLoad(problem.Loads(), loadId);
    set = load_->setId;
  } else {
    if (!loadId.empty())
      throw Util::Error("both a <Load> ('" + loadId + "') and a <BoundaryCondition> ('" +
                            reactionId + "') give F",
                        {}, "name one: LoadId (force control) or ReactionId (displacement control)");
    FindCondition(problem.BoundaryConditions(), reactionId);
    set = condition_->setId;
  }
  const DEM::DiscreteDomain& domain = problem.Domain();
  (void)DEM::EquivalentCylinder::Compute(domain, faces_.min, faces_.max, faces_.radius, true);
  loaded_ = ElementIndices(domain, set);
}

void TensionTest::FindLoad(const std::vector<DEM::LoadInput>& loads, const std::string& loadId) {
  if (loads.empty())
    throw Util::Error("the input has no <Load>, so there is no force F for eq 3.11", {},
                      "apply the tension with a <Load> on a face (SPEC §6.1) and ApplyLoad, or "
                      "measure the reaction of a displaced face (ReactionId)");
  std::string ids;
  for (const DEM::LoadInput& load : loads) {
    if (loadId.empty() || load.id == loadId) {
      load_ = &load;
      return;
    }
    ids += (ids.empty() ? "'" : ", '") + load.id + "'";
  }
  throw Util::Error("no <Load> '" + loadId + "'", {}, "the loads are " + ids);
}

void TensionTest::FindCondition(const std::vector<DEM::BoundaryConditionInput>& conditions,
                                const std::string& reactionId) {
  std::string ids;
  for (const DEM::BoundaryConditionInput& c : conditions) {
    if (c.id == reactionId) {
      condition_ = &c;
      return;
    }
    ids += (ids.empty() ? "'" : ", '") + c.id + "'";
  }
  throw Util::Error("no <BoundaryCondition> '" + reactionId + "'", {},
                    ids.empty() ? "the input has none" : "the conditions are " + ids);
}

DEM::TensionElasticity TensionTest::Measure(const DEM::ComputeProblem& problem,
                                            const DEM::DiscreteDomain& domain,
                                            double* force) const {
  const DEM::EquivalentCylinder initial =
      DEM::EquivalentCylinder::Compute(domain, faces_.min, faces_.max, faces_.radius, true);
  const DEM::EquivalentCylinder current =
      DEM::EquivalentCylinder::Compute(domain, faces_.min, faces_.max, faces_.radius, false);
  double faceX = 0.; // outward direction of the loaded face, from its reference centroid
  for (std::uint32_t i : loaded_) faceX += domain.Elements().initialPosition.x[i];
  faceX /= static_cast<double>(loaded_.size());
  const double middle = initial.axisOrigin.x() + 0.5 * initial.length;
  const double outward = faceX >= middle ? 1. : -1.;
  double pull = 0.;
  if (load_) {
    pull = problem.Evaluate(load_->totalForce).x();
  } else {
    for (std::uint32_t i : loaded_) pull -= domain.Elements().force.x[i];
  }
  const double f = outward * pull;
  if (force) *force = f;
  return DEM::TensionElasticity::Measure(initial, current, f); // SPEC eqs 3.11-3.12
}

} // namespace Plugins
