// UpdateDiscreteShape (UpdateDiscreteShape3D): refreshes the equivalent cylinder of the sample
// (thesis §3.4.1, DEM::EquivalentCylinder) from the current positions for the sensors
// (EquivalentLength, EquivalentRadius). The thesis lists the plugin without describing it
// (GAP-8); this is our reading. Without the face sets it does nothing and warns once.

#include "DiscreteShape.hpp"

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/EquivalentCylinder.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"MinSet", "string", "xMin", "", "element set of the xMin end face"},
    {"MaxSet", "string", "xMax", "", "element set of the xMax end face"},
    {"RadiusSet", "string", "radius", "", "element set of the lateral surface"},
};

class UpdateDiscreteShape final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    minSet_ = ReadString(element, attributeSpecs, "MinSet");
    maxSet_ = ReadString(element, attributeSpecs, "MaxSet");
    radiusSet_ = ReadString(element, attributeSpecs, "RadiusSet");
  }

  void Init(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    usable_ = true;
    for (const std::string* id : {&minSet_, &maxSet_, &radiusSet_})
      if (!domain.HasElementSet(*id) || domain.GetElementSet(*id).Empty()) {
        Util::Log(Util::Logger::Level::Warning)
            << "UpdateDiscreteShape: the sample has no non-empty element set '" << *id
            << "', the equivalent cylinder is not computed";
        usable_ = false;
        return;
      }
    minElements_ = domain.GetElementSet(minSet_);
    maxElements_ = domain.GetElementSet(maxSet_);
    radiusElements_ = domain.GetElementSet(radiusSet_);
  }

  // The shared cylinder, which sensors of later iterations read until the next Run.
  void SaveState(DEM::StateRecord& state) const override {
    if (!usable_ || !shape_ || !shape_->valid) return;
    const DEM::EquivalentCylinder& c = shape_->cylinder;
    state.Put("cylinder", std::vector<double>{c.length, c.radius, c.axisOrigin.x(),
                                              c.axisOrigin.y(), c.axisOrigin.z(), c.volume});
    state.PutInteger("iteration", shape_->iteration);
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    Init(problem);
    if (!usable_ || state.doubles.count("cylinder") == 0) return;
    const std::vector<double>& v = state.Doubles("cylinder");
    if (v.size() != 6) throw Util::Error("the saved equivalent cylinder is inconsistent");
    DiscreteShape& shape = problem.Service<DiscreteShape>();
    shape.cylinder.length = v[0];
    shape.cylinder.radius = v[1];
    shape.cylinder.axisOrigin = Eigen::Vector3d(v[2], v[3], v[4]);
    shape.cylinder.volume = v[5];
    shape.iteration = state.Integer("iteration");
    shape.valid = true;
    shape_ = &shape;
  }

  void Run(DEM::ComputeProblem& problem) override {
    if (!usable_) return;
    const DEM::DiscreteDomain& domain = problem.Domain();
    DiscreteShape& shape = problem.Service<DiscreteShape>();
    shape_ = &shape;
    shape.cylinder = DEM::EquivalentCylinder::Compute(domain, minElements_, maxElements_,
                                                      radiusElements_, false);
    shape.iteration = domain.iteration;
    shape.valid = true;
  }

private:
  std::string minSet_, maxSet_, radiusSet_;
  DEM::ElementSet minElements_, maxElements_, radiusElements_;
  bool usable_ = false;
  const DiscreteShape* shape_ = nullptr; // the problem's, once Run or Restore found it
};

} // namespace

GRANOO_REGISTER_PLUGIN(UpdateDiscreteShape, "UpdateDiscreteShape", ({"UpdateDiscreteShape3D"}),
                       "Refreshes the equivalent cylinder of the sample for the sensors (our "
                       "reading of the undocumented thesis plugin, GAP-8)", (attributeSpecs))

} // namespace Plugins
