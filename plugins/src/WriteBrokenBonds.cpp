// WriteBrokenBonds: the log of the micro-cracks (thesis §4.4.1: a broken beam is a
// micro-crack, its position the crack's): one tab-separated row per bond, in
// OutDir/BrokenBonds.txt, written at the first call after the bond broke (place it after
// ApplyBondLoad, every iteration to miss none): its iteration and time of rupture, its index
// and two elements, and the position where it broke (the mid-point of its elements then;
// inside the periodic cell in a periodic domain). Bonds already broken when the run starts are
// logged at its first call. A call without a new break scans nothing but the break count.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/Plugins/TableFile.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"File", "string", "BrokenBonds.txt", "", "output file name, in OutDir"},
};

class WriteBrokenBonds final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    fileName_ = ReadFilePrefix(element, attributeSpecs, "File");
  }

  void Init(DEM::ComputeProblem& problem) override {
    file_.Create(problem.OutputPath(fileName_),
                 "Iteration[-]\tTime[s]\tBond[-]\tFirst[-]\tSecond[-]\tPositionX[m]"
                 "\tPositionY[m]\tPositionZ[m]\n");
    logged_.clear();
  }

  void SaveState(DEM::StateRecord& state) const override {
    file_.SaveSize(state, "file");
    std::vector<std::int64_t> logged;
    for (std::size_t k = 0; k < logged_.size(); ++k)
      if (logged_[k]) logged.push_back(static_cast<std::int64_t>(k));
    state.Put("logged", std::move(logged));
    state.PutInteger("count", static_cast<std::int64_t>(count_));
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    file_.Reopen(problem.OutputPath(fileName_), state, "file");
    logged_.assign(problem.Domain().BondCount(), 0);
    for (std::int64_t k : state.Integers("logged")) logged_.at(static_cast<std::size_t>(k)) = 1;
    count_ = static_cast<std::size_t>(state.Integer("count"));
  }

  void Run(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    const std::size_t broken = domain.BrokenBondCount();
    if (broken == count_) return;
    count_ = broken;
    const DEM::BondArrays& b = domain.Bonds();
    logged_.resize(b.Size(), 0);
    for (std::size_t k = 0; k < b.Size(); ++k) {
      if (!b.broken[k] || logged_[k]) continue;
      logged_[k] = 1;
      const Eigen::Vector3d p = domain.Periodicity().Wrapped(b.brokenPosition.Get(k));
      file_.Print("%lld\t%.17g\t%zu\t%u\t%u\t%.17g\t%.17g\t%.17g\n",
                  static_cast<long long>(b.brokenIteration[k]), b.brokenTime[k], k, b.first[k],
                  b.second[k], p.x(), p.y(), p.z());
    }
    file_.Flush();
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    const std::vector<std::uint32_t>& renumbered = problem.Domain().LastBondRenumbering();
    logged_.resize(renumbered.size(), 0); // bonds added since the last call included
    KeepIf(logged_, renumbered);
    count_ = problem.Domain().BrokenBondCount();
  }

private:
  std::string fileName_;
  TableFile file_;
  std::vector<std::uint8_t> logged_;
  std::size_t count_ = 0;
};

} // namespace

GRANOO_REGISTER_PLUGIN(WriteBrokenBonds, "WriteBrokenBonds", ({}),
                       "Logs every bond that breaks (iteration, time, bond, elements, position: "
                       "the micro-cracks of thesis §4.4.1) to a tab-separated file",
                       (attributeSpecs))

} // namespace Plugins
