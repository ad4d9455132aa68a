#include "TensionTest.hpp"

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/TensionSpecimen.hpp"
#include "GranOO/Util/Error.hpp"

namespace Plugins {

namespace {

// The input of that Id (an empty Id: the first one); Util::Error listing the Ids otherwise.
template <class Input>
const Input& FindById(const std::vector<Input>& inputs, const std::string& id, const char* tag,
                      const char* plural) {
  std::string ids;
  for (const Input& input : inputs) {
    if (id.empty() || input.id == id) return input;
    ids += (ids.empty() ? "'" : ", '") + input.id + "'";
  }
  throw Util::Error(std::string("no ") + tag + " '" + id + "'", {},
                    ids.empty() ? std::string("the input has none")
                                : std::string("the ") + plural + " are " + ids);
}

} // namespace

TensionTest::TensionTest(DEM::ComputeProblem& problem, const std::string& loadId,
                         const std::string& reactionId, const Faces& faces)
    : faces_(faces) {
  std::string set;
  if (reactionId.empty()) {
    if (problem.Loads().empty())
      throw Util::Error("the input has no <Load>, so there is no force F for eq 3.11", {},
                        "apply the tension with a <Load> on a face (thesis §3.4.1) and ApplyLoad, "
                        "or measure the reaction of a displaced face (ReactionId)");
    load_ = &FindById(problem.Loads(), loadId, "<Load>", "loads");
    set = load_->setId;
  } else {
    if (!loadId.empty())
      throw Util::Error("both a <Load> ('" + loadId + "') and a <BoundaryCondition> ('" +
                            reactionId + "') give F",
                        {}, "name one: LoadId (force control) or ReactionId (displacement control)");
    condition_ = &FindById(problem.BoundaryConditions(), reactionId, "<BoundaryCondition>",
                           "conditions");
    set = condition_->setId;
  }
  const DEM::DiscreteDomain& domain = problem.Domain();
  (void)Reference(domain); // the face sets must give a specimen
  loaded_ = ElementIndices(domain, set);
}

DEM::TensionElasticity TensionTest::Measure(const DEM::ComputeProblem& problem,
                                            const DEM::DiscreteDomain& domain,
                                            double* force) const {
  const DEM::TensionSpecimen initial = Reference(domain);
  const DEM::TensionSpecimen current =
      DEM::TensionSpecimen::Compute(domain, faces_.min, faces_.max, faces_.radius, false);
  double faceX = 0.; // outward direction of the loaded face, from its reference centroid
  for (std::uint32_t i : loaded_) faceX += domain.Elements().initialPosition.x[i];
  faceX /= static_cast<double>(loaded_.size());
  const double outward = faceX >= initial.Middle() ? 1. : -1.;
  double pull = 0.;
  if (load_) {
    pull = problem.Evaluate(load_->totalForce).x();
  } else {
    for (std::uint32_t i : loaded_) pull -= domain.Elements().force.x[i];
  }
  const double f = outward * pull;
  if (force) *force = f;
  return DEM::TensionElasticity::Measure(initial, current, f); // thesis eqs 3.11-3.12
}

DEM::TensionSpecimen TensionTest::Reference(const DEM::DiscreteDomain& domain) const {
  return DEM::TensionSpecimen::Compute(domain, faces_.min, faces_.max, faces_.radius, true);
}

DEM::GaugeSection TensionTest::Gauge(const DEM::DiscreteDomain& domain,
                                     const DEM::GaugeSection::Options& options) const {
  return DEM::GaugeSection::Measure(domain, Reference(domain), options);
}

} // namespace Plugins
