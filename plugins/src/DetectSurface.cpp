// DetectSurface: the outer surface of a set seen along a direction (thesis Appendix K; the
// abraded surface of the lapping block, seen from the tool: Direction (0, -1, 0)), found by
// DEM::ExternalSurface on a grid of lines of step Spacing (default: the set's mean radius, as
// in the thesis), into the element set `Set` (created if needed). It runs at its first call and
// then after every step that broke bonds (the surface only changes when material leaves).
// Results: the surface's element count and mean height along the direction's axis.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/ExternalSurface.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

#include <array>
#include <cmath>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Among", "string", "Global", "", "Id of the element set whose surface is found"},
    {"Set", "string", "AbradedSurface", "", "Id of the element set that receives the surface"},
    {"DirectionX", "double", "0", "", "the direction the surface faces (towards the tool), X"},
    {"DirectionY", "double", "-1", "", "the direction, Y"},
    {"DirectionZ", "double", "0", "", "the direction, Z"},
    {"Spacing", "double", "0", "m", "step of the grid of lines (0: the set's mean radius)"},
};

class DetectSurface final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    among_ = ReadString(element, attributeSpecs, "Among");
    surface_ = ReadString(element, attributeSpecs, "Set");
    Require(among_ != surface_, element, "Set", "the surface set cannot be the set searched",
            "Among is the block's set, Set the one that receives its surface");
    Require(surface_ != DEM::DiscreteDomain::GlobalSetId, element, "Set",
            "the surface set cannot be Global", "e.g. Set=\"AbradedSurface\"");
    const std::array<const char*, 3> names{"DirectionX", "DirectionY", "DirectionZ"};
    for (int a = 0; a < 3; ++a) {
      direction_[a] = ReadDouble(element, attributeSpecs, names[a]);
      Require(std::isfinite(direction_[a]), element, names[a], "the direction is not finite",
              "e.g. DirectionY=\"-1\"");
    }
    Require(direction_.norm() > 0., element, "DirectionY", "the direction is zero",
            "the abraded surface faces the tool: DirectionY=\"-1\"");
    spacing_ = ReadDouble(element, attributeSpecs, "Spacing");
    Require(spacing_ >= 0. && std::isfinite(spacing_), element, "Spacing",
            "the spacing must be 0 (the mean radius) or positive", "in m");
    where_ = element.Where("DirectionY");
  }

  // The break count of the last detection: the surface set is in the domain, found at that
  // time's positions, and is not found again until a bond breaks.
  void SaveState(DEM::StateRecord& state) const override {
    state.PutInteger("lastBroken", lastBroken_ == SIZE_MAX ? -1 : std::int64_t(lastBroken_));
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    Init(problem);
    const std::int64_t last = state.Integer("lastBroken");
    lastBroken_ = last < 0 ? SIZE_MAX : static_cast<std::size_t>(last);
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    const std::size_t broken = domain.BrokenBondCount();
    if (broken == lastBroken_) return; // no new break: the surface is that of last time
    lastBroken_ = broken;
    const std::vector<std::uint32_t> members = ElementIndices(domain, among_);
    const DEM::ElementArrays& e = domain.Elements();
    const double spacing = spacing_ > 0. ? spacing_ : MeanSphereRadius(domain, members);
    std::vector<std::uint32_t> found;
    try {
      found = DEM::ExternalSurface::Find(domain, members, direction_, spacing);
    } catch (const Util::Error& error) {
      throw Util::Error(error.Message(), where_, error.Hint());
    }
    if (!domain.HasElementSet(surface_)) domain.CreateElementSet(surface_);
    DEM::ElementSet& set = domain.ElementSetRef(surface_);
    set = DEM::ElementSet(surface_);
    double height = 0.;
    const Eigen::Vector3d unit = direction_.normalized();
    for (const std::uint32_t i : found) {
      set.Add(i);
      height += e.position.Get(i).dot(unit);
    }
    problem.SetResult("surface_elements", static_cast<double>(found.size()));
    if (!found.empty()) problem.SetResult("surface_position", height / found.size());
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info) << "DetectSurface: " << found.size() << " elements of '"
                                           << among_ << "' in '" << surface_
                                           << "' at iteration " << domain.iteration;
  }

private:
  std::string among_, surface_;
  Eigen::Vector3d direction_ = -Eigen::Vector3d::UnitY();
  double spacing_ = 0.;
  Util::SourceLocation where_;
  std::size_t lastBroken_ = SIZE_MAX;
};

} // namespace

GRANOO_REGISTER_PLUGIN(DetectSurface, "DetectSurface", ({}),
                       "The outer surface of a set seen along a direction (thesis Appendix K, "
                       "the abraded surface) into an element set, after steps that broke bonds",
                       (attributeSpecs))

} // namespace Plugins
