// DetectWear: after every step that broke bonds, the elements of a set (the silica block) are
// grouped into the clusters that intact bonds hold together (thesis Appendix I; union-find,
// DEM::BondClusters); the largest cluster is the block and every other one is wear: the element
// set `Set` is made of exactly those elements (created if needed), and the set `Block`, when
// given, of the block's (the abraded surface and the pair laws then tell the two apart: thesis
// Table 4.2 gives the block's own contacts and the wear's different laws). Results: the wear elements
// and clusters of the last detection. Place it after ApplyBondLoad (which breaks the bonds).
// With Remove="yes", the wear elements that have left the periodic cell (their centre crossed
// a periodic face since the start: a wrap count other than at their reference position) are
// deleted at every call (thesis §4.3.2: evacuated through the tool's grooves, where abrasives
// recirculate); every plugin follows the renumbering (PlugIn::ElementsRemoved).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/BondClusters.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Among", "string", "Global", "", "Id of the element set whose clusters are found"},
    {"Set", "string", "Wear", "", "Id of the element set that receives the wear elements"},
    {"Block", "string", "", "", "Id of the element set that receives the block's elements (\"\": none)"},
    {"Remove", "bool", "no", "", "delete the wear elements that leave the periodic cell"},
};

class DetectWear final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    among_ = ReadString(element, attributeSpecs, "Among");
    wear_ = ReadString(element, attributeSpecs, "Set");
    Require(among_ != wear_, element, "Set", "the wear set cannot be the set searched",
            "Among is the block's set, Set the one that receives its fragments");
    Require(wear_ != DEM::DiscreteDomain::GlobalSetId, element, "Set",
            "the wear set cannot be Global", "e.g. Set=\"Wear\"");
    block_ = ReadString(element, attributeSpecs, "Block");
    Require(block_ != among_ && block_ != wear_ && block_ != DEM::DiscreteDomain::GlobalSetId,
            element, "Block", "the block set must differ from Among, Set and Global",
            "e.g. Block=\"Block\"");
    remove_ = ReadBool(element, attributeSpecs, "Remove");
    where_ = element.Where("Remove");
  }

  void Init(DEM::ComputeProblem& problem) override {
    if (remove_ && !problem.Domain().Periodicity().Any())
      throw Util::Error("Remove deletes the wear that leaves the periodic cell, but the domain "
                        "is not periodic", where_, "make it periodic (SetPeriodicity, cooker "
                        "box --periodic) or remove Remove");
    removed_ = 0;
  }

  void Run(DEM::ComputeProblem& problem) override {
    Detect(problem);
    if (remove_) RemoveEscaped(problem);
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    lastBroken_ = problem.Domain().BrokenBondCount(); // the sets were renumbered with it
  }

  void SaveState(DEM::StateRecord& state) const override {
    state.Put("counts", std::vector<std::int64_t>{
                            lastBroken_ == SIZE_MAX ? -1 : std::int64_t(lastBroken_),
                            std::int64_t(removed_), std::int64_t(lastReported_)});
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    Init(problem);
    const std::vector<std::int64_t>& counts = state.Integers("counts");
    if (counts.size() != 3) throw Util::Error("the saved state of DetectWear is inconsistent");
    lastBroken_ = counts[0] < 0 ? SIZE_MAX : static_cast<std::size_t>(counts[0]);
    removed_ = static_cast<std::size_t>(counts[1]);
    lastReported_ = static_cast<std::size_t>(counts[2]);
  }

private:
  // The wear elements whose centre has crossed a periodic face since the reference state.
  void RemoveEscaped(DEM::ComputeProblem& problem) {
    DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::ElementArrays& e = domain.Elements();
    const DEM::PeriodicBox& box = domain.Periodicity();
    std::vector<std::uint32_t> escaped;
    for (const std::uint32_t i : domain.ElementSetRef(wear_))
      for (int a = 0; a < 3; ++a)
        if (box.WrapCount(a, e.position.Get(i)[a]) != box.WrapCount(a, e.initialPosition.Get(i)[a])) {
          escaped.push_back(i);
          break;
        }
    if (escaped.empty()) return;
    domain.RemoveElements(escaped);
    removed_ += escaped.size();
    problem.SetResult("wear_removed", static_cast<double>(removed_));
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info) << "DetectWear: " << escaped.size()
                                           << " wear elements left the cell at iteration "
                                           << domain.iteration << " and were removed";
  }

  void Detect(DEM::ComputeProblem& problem) {
    DEM::DiscreteDomain& domain = problem.Domain();
    const std::size_t broken = domain.BrokenBondCount();
    if (broken == lastBroken_) return; // no new break: the clusters are those of last time
    lastBroken_ = broken;
    const std::vector<std::uint32_t> members = ElementIndices(domain, among_);
    const DEM::BondClusters clusters = DEM::BondClusters::Of(domain, members);
    DEM::ElementSet& wear = EmptySet(domain, wear_);
    DEM::ElementSet* block = block_.empty() ? nullptr : &EmptySet(domain, block_);
    if (!members.empty()) {
      const std::uint32_t largest = clusters.Largest();
      for (std::size_t k = 0; k < members.size(); ++k)
        if (clusters.label[k] != largest) wear.Add(members[k]);
        else if (block) block->Add(members[k]);
    }
    const std::size_t fragments = clusters.Count() > 0 ? clusters.Count() - 1 : 0;
    problem.SetResult("wear_elements", static_cast<double>(wear.Size()));
    problem.SetResult("wear_clusters", static_cast<double>(fragments));
    if (!problem.Quiet() && wear.Size() != lastReported_)
      Util::Log(Util::Logger::Level::Info)
          << "DetectWear: " << wear.Size() << " elements of '" << among_ << "' in " << fragments
          << " clusters off the block, at iteration " << domain.iteration;
    lastReported_ = wear.Size();
  }

  static DEM::ElementSet& EmptySet(DEM::DiscreteDomain& domain, const std::string& id) {
    if (!domain.HasElementSet(id)) domain.CreateElementSet(id);
    DEM::ElementSet& set = domain.ElementSetRef(id);
    set = DEM::ElementSet(id);
    return set;
  }

  std::string among_, wear_, block_;
  bool remove_ = false;
  Util::SourceLocation where_;
  std::size_t removed_ = 0;
  std::size_t lastBroken_ = SIZE_MAX, lastReported_ = 0;
};

} // namespace

GRANOO_REGISTER_PLUGIN(DetectWear, "DetectWear", ({}),
                       "After steps that broke bonds, puts every cluster of a set but the "
                       "largest (the block) into a wear set (thesis Appendix I, union-find)",
                       (attributeSpecs))

} // namespace Plugins
