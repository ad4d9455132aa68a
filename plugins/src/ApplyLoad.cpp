// ApplyLoad (ApplyLoad3D): applies every <Load> of the input. The total force F(t) of a load is
// spread equally over the n elements of its set, each receiving F/n (thesis Appendix B.6,
// eq 3.10).
//
// External work (thesis eq D.3) by the trapezoidal rule between successive applications k-1, k:
//   W += sum_i 1/2 (F_{k-1} + F_k)/n . (x_i,k - x_i,k-1) = 1/2 (F_{k-1} + F_k) . (c_k - c_{k-1})
// where c is the centroid of the set (all elements carry the same force), so one vector per load
// is kept instead of every element's previous position.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"

namespace Plugins {
namespace {

class ApplyLoad final : public DEM::PlugIn {
public:
  void Init(DEM::ComputeProblem& problem) override {
    loads_.clear();
    for (const DEM::LoadInput& input : problem.Loads()) {
      Applied load;
      load.input = &input;
      load.elements = ElementIndices(problem.Domain(), input.setId);
      if (load.elements.empty())
        throw Util::Error("the element set '" + input.setId + "' of Load '" + input.id +
                              "' is empty",
                          {}, "a total force needs at least one element to act on");
      loads_.push_back(std::move(load));
    }
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    DEM::ElementArrays& e = domain.Elements();
    for (Applied& load : loads_) {
      const Eigen::Vector3d total = problem.Evaluate(load.input->totalForce);
      const double n = static_cast<double>(load.elements.size());
      const Eigen::Vector3d share = total / n; // thesis eq 3.10
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (std::uint32_t i : load.elements) {
        e.force.Add(i, share);
        centroid += e.position.Get(i);
      }
      centroid /= n;
      if (load.started)
        domain.energy.externalWork += 0.5 * (load.previousForce + total).dot(
                                                centroid - load.previousCentroid); // eq D.3
      load.previousForce = total;
      load.previousCentroid = centroid;
      load.started = true;
    }
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    for (Applied& load : loads_) {
      KeepRenumbered(load.elements, problem.Domain().LastElementRenumbering());
      if (load.elements.empty())
        throw CannotFollowRemoval("ApplyLoad", "every element of the set '" +
                                                   load.input->setId + "' of Load '" +
                                                   load.input->id + "' was removed");
    }
  }

private:
  struct Applied {
    const DEM::LoadInput* input = nullptr;
    std::vector<std::uint32_t> elements;
    bool started = false;
    Eigen::Vector3d previousForce = Eigen::Vector3d::Zero();
    Eigen::Vector3d previousCentroid = Eigen::Vector3d::Zero();
  };
  std::vector<Applied> loads_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyLoad, "ApplyLoad", ({"ApplyLoad3D"}),
                       "Applies the <Load> total forces, F/n on each element of the set, and "
                       "adds their work to the external work", ({}))

} // namespace Plugins
