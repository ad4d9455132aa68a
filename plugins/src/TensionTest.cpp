#include "TensionTest.hpp"

#include "PlugInSupport.hpp"

#include "GranOO/DEM/EquivalentCylinder.hpp"
#include "GranOO/Util/Error.hpp"

namespace Plugins {

TensionTest::TensionTest(DEM::ComputeProblem& problem, const std::string& loadId,
                         const Faces& faces)
    : faces_(faces) {
  const std::vector<DEM::LoadInput>& loads = problem.Loads();
  if (loads.empty())
    throw Util::Error("the input has no <Load>, so there is no force F for eq 3.11", {},
                      "apply the tension with a <Load> on a face (SPEC §6.1) and ApplyLoad");
  std::string ids;
  for (const DEM::LoadInput& load : loads) {
    if (loadId.empty() || load.id == loadId) {
      load_ = &load;
      break;
    }
    ids += (ids.empty() ? "'" : ", '") + load.id + "'";
  }
  if (!load_) throw Util::Error("no <Load> '" + loadId + "'", {}, "the loads are " + ids);
  const DEM::DiscreteDomain& domain = problem.Domain();
  (void)DEM::EquivalentCylinder::Compute(domain, faces_.min, faces_.max, faces_.radius, true);
  loaded_ = ElementIndices(domain, load_->setId);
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
  const double f = outward * problem.Evaluate(load_->totalForce).x();
  if (force) *force = f;
  return DEM::TensionElasticity::Measure(initial, current, f); // SPEC eqs 3.11-3.12
}

} // namespace Plugins
