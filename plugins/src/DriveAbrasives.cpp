// DriveAbrasives: the motion of the lapping abrasives (thesis §4.3.4), imposed after the
// integrators on the elements of a set, from the motion of a tool (a plane element's set):
//   SemiFree (the thesis's model): along DriveAxis the abrasives follow the tool's
//            displacement, along HeldAxis they keep their height (no bouncing on load peaks),
//            along the third axis and in rotation they are free;
//   Bound:   embedded in the tool: they translate with it and do not turn (grinding);
//   Free:    nothing is imposed (loose abrasives, lapping): the contacts alone move them.
// The imposed components get the tool's velocity (or zero) and zero acceleration; the kinetic
// energy is summed again. The supports' work is not counted in the external work.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <cmath>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Set", "string", std::nullopt, "", "Id of the element set of the abrasives"},
    {"Tool", "string", std::nullopt, "", "Id of the element set holding the tool (a plane)"},
    {"Mode", "string", "SemiFree", "", "SemiFree, Bound or Free (thesis §4.3.4)"},
    {"DriveAxis", "string", "X", "", "SemiFree: the axis along which the abrasives follow the tool"},
    {"HeldAxis", "string", "Y", "", "SemiFree: the axis along which they keep their height"},
};

enum class Mode { SemiFree, Bound, Free };

class DriveAbrasives final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    setId_ = ReadString(element, attributeSpecs, "Set");
    toolId_ = ReadString(element, attributeSpecs, "Tool");
    const std::string mode = ReadString(element, attributeSpecs, "Mode");
    Require(mode == "SemiFree" || mode == "Bound" || mode == "Free", element, "Mode",
            "unknown mode '" + mode + "'", "SemiFree, Bound or Free");
    mode_ = mode == "SemiFree" ? Mode::SemiFree : mode == "Bound" ? Mode::Bound : Mode::Free;
    drive_ = ReadAxis(element, attributeSpecs, "DriveAxis");
    held_ = ReadAxis(element, attributeSpecs, "HeldAxis");
    Require(drive_ != held_, element, "HeldAxis", "the held axis is the drive axis",
            "the thesis drives X and holds Y");
    where_ = element.Where("Tool");
  }

  void Init(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::ElementArrays& e = domain.Elements();
    const std::vector<std::uint32_t> abrasives = ElementIndices(domain, setId_);
    const std::vector<std::uint32_t> tool = ElementIndices(domain, toolId_);
    if (tool.size() != 1 || !e.IsPlane(tool[0]))
      throw Util::Error("the tool set '" + toolId_ + "' must hold one plane element", where_,
                        "create it with CreatePlane");
    tool_ = tool[0];
    toolStart_ = e.position.Get(tool_);
    abrasives_.clear();
    for (const std::uint32_t i : abrasives) {
      if (e.IsPlane(i))
        throw Util::Error("abrasive " + std::to_string(i) + " of set '" + setId_ +
                              "' is a plane", where_, "the abrasives are spheres");
      abrasives_.push_back({i, e.position.Get(i)});
    }
  }

  void Run(DEM::ComputeProblem& problem) override {
    if (mode_ == Mode::Free) return;
    DEM::DiscreteDomain& domain = problem.Domain();
    DEM::ElementArrays& e = domain.Elements();
    const Eigen::Vector3d moved = e.position.Get(tool_) - toolStart_;
    const Eigen::Vector3d velocity = e.velocity.Get(tool_);
    Eigen::Vector3d imposed = Eigen::Vector3d::Ones(); // Bound: every component
    if (mode_ == Mode::SemiFree) imposed = Eigen::Vector3d::Unit(drive_) + Eigen::Vector3d::Unit(held_);
    const Eigen::Vector3d free = Eigen::Vector3d::Ones() - imposed;
    // SemiFree holds the height: the tool's motion along the held axis is not followed.
    const Eigen::Vector3d follow =
        mode_ == Mode::SemiFree ? Eigen::Vector3d(Eigen::Vector3d::Unit(drive_))
                                : Eigen::Vector3d(Eigen::Vector3d::Ones());
    for (const Abrasive& abrasive : abrasives_) {
      const std::uint32_t i = abrasive.index;
      const Eigen::Vector3d target = abrasive.start + moved.cwiseProduct(follow);
      e.position.Set(i, target.cwiseProduct(imposed) + e.position.Get(i).cwiseProduct(free));
      e.velocity.Set(i, velocity.cwiseProduct(follow) + e.velocity.Get(i).cwiseProduct(free));
      e.acceleration.Set(i, e.acceleration.Get(i).cwiseProduct(free));
      if (mode_ == Mode::Bound) {
        e.angularVelocity.Set(i, Eigen::Vector3d::Zero());
        e.angularAcceleration.Set(i, Eigen::Vector3d::Zero());
        e.orientation.Set(i, e.initialOrientation.Get(i));
      }
    }
    SumKineticEnergy(domain);
  }

  // The start positions of Init (the tool's and each abrasive's).
  void SaveState(DEM::StateRecord& state) const override {
    std::vector<std::int64_t> indices{tool_};
    std::vector<double> starts(toolStart_.data(), toolStart_.data() + 3);
    for (const Abrasive& a : abrasives_) {
      indices.push_back(a.index);
      starts.insert(starts.end(), a.start.data(), a.start.data() + 3);
    }
    state.Put("elements", std::move(indices));
    state.Put("starts", std::move(starts));
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    Init(problem);
    const std::vector<std::int64_t>& indices = state.Integers("elements");
    const std::vector<double>& starts = state.Doubles("starts");
    if (indices.empty() || starts.size() != 3 * indices.size())
      throw Util::Error("the saved state of the abrasives is inconsistent");
    tool_ = static_cast<std::uint32_t>(indices[0]);
    toolStart_ = Eigen::Vector3d(starts.data());
    abrasives_.clear();
    for (std::size_t k = 1; k < indices.size(); ++k)
      abrasives_.push_back({static_cast<std::uint32_t>(indices[k]),
                            Eigen::Vector3d(starts.data() + 3 * k)});
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    const std::vector<std::uint32_t>& renumbered = problem.Domain().LastElementRenumbering();
    if (renumbered[tool_] == UINT32_MAX)
      throw CannotFollowRemoval("DriveAbrasives", "its tool was removed");
    tool_ = renumbered[tool_];
    KeepRenumbered(abrasives_, renumbered, [](Abrasive& a) -> std::uint32_t& { return a.index; });
  }

private:
  struct Abrasive {
    std::uint32_t index;
    Eigen::Vector3d start; // its position at Init
  };
  std::string setId_, toolId_;
  Mode mode_ = Mode::SemiFree;
  int drive_ = 0, held_ = 1;
  Util::SourceLocation where_;
  std::vector<Abrasive> abrasives_;
  std::uint32_t tool_ = 0;
  Eigen::Vector3d toolStart_ = Eigen::Vector3d::Zero();
};

} // namespace

GRANOO_REGISTER_PLUGIN(DriveAbrasives, "DriveAbrasives", ({}),
                       "Imposes the abrasives' motion from the tool's: semi-free (the thesis's: "
                       "X with the tool, Y held, Z free), bound or free (thesis §4.3.4)",
                       (attributeSpecs))

} // namespace Plugins
