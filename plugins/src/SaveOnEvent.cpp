// SaveOnEvent: snapshots of the domain at the "crises" of a lapping run (thesis §4.4.1: the
// bursts of breaks are too short for a fixed sampling interval to catch, so the thesis measured
// when a bond approached its failure stress; the threshold is not given, GAP-35,
// docs/decisions.md). After the bond forces of a step (place it after ApplyBondLoad), a
// snapshot is written when the largest stress ratio of the intact bonds reaches Threshold or a
// bond broke since the last call, and at least MinSpacing iterations have passed since the
// last snapshot: OutDir/<Name>_<iteration>.gdd and/or .vtu (Format gdd, vtk or both; the .vtu
// frames are listed in OutDir/<Name>.pvd), and a row in OutDir/<Name>.txt: iteration, time,
// the largest stress ratio, the broken bonds so far.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/Plugins/TableFile.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/VtkCollection.hpp"
#include "GranOO/DEM/VtkFile.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Name", "string", "Event", "", "file name prefix of the snapshots, in OutDir"},
    {"Threshold", "double", "0.9", "",
     "largest stress ratio (stress over failure stress) that triggers a snapshot, in (0, 1]"},
    {"OnBreak", "bool", "yes", "", "a step that broke a bond triggers a snapshot too"},
    {"MinSpacing", "int", "1000", "", "fewest iterations between two snapshots (>= 1)"},
    {"Format", "string", "both", "", "gdd, vtk or both"},
};

class SaveOnEvent final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    name_ = ReadFilePrefix(element, attributeSpecs, "Name");
    threshold_ = ReadDouble(element, attributeSpecs, "Threshold");
    Require(threshold_ > 0. && threshold_ <= 1., element, "Threshold",
            "the threshold is a stress ratio in (0, 1], not " + Text(threshold_),
            "0.9: a bond at 90 % of its failure stress");
    onBreak_ = ReadBool(element, attributeSpecs, "OnBreak");
    spacing_ = ReadInt(element, attributeSpecs, "MinSpacing");
    Require(spacing_ >= 1, element, "MinSpacing", "the spacing must be at least 1 iteration",
            "e.g. MinSpacing=\"1000\"");
    const std::string format = ReadString(element, attributeSpecs, "Format");
    Require(format == "gdd" || format == "vtk" || format == "both", element, "Format",
            "unknown format '" + format + "'", "gdd, vtk or both");
    gdd_ = format != "vtk";
    vtk_ = format != "gdd";
  }

  void Init(DEM::ComputeProblem& problem) override {
    if (vtk_) collection_ = std::make_unique<DEM::VtkCollection>(problem.OutputPath(name_ + ".pvd"));
    log_.Create(problem.OutputPath(name_ + ".txt"),
                "Iteration[-]\tTime[s]\tLargestStressRatio[-]\tBrokenBonds[-]\n");
    last_ = -1;
    broken_ = problem.Domain().BrokenBondCount();
  }

  void SaveState(DEM::StateRecord& state) const override {
    if (vtk_) collection_->SaveState(state, "pvd");
    log_.SaveSize(state, "log");
    state.PutInteger("last", last_);
    state.PutInteger("broken", static_cast<std::int64_t>(broken_));
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    if (vtk_) {
      collection_ = std::make_unique<DEM::VtkCollection>(problem.OutputPath(name_ + ".pvd"));
      collection_->Restore(state, "pvd");
    }
    log_.Reopen(problem.OutputPath(name_ + ".txt"), state, "log");
    last_ = state.Integer("last");
    broken_ = static_cast<std::size_t>(state.Integer("broken"));
  }

  void Run(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::BondArrays& b = domain.Bonds();
    double largest = 0.;
    for (std::size_t k = 0; k < b.Size(); ++k)
      if (!b.broken[k]) largest = std::max(largest, b.stressRatio[k]);
    const std::size_t broken = domain.BrokenBondCount();
    const bool broke = broken != broken_;
    broken_ = broken;
    const bool due = last_ < 0 || domain.iteration - last_ >= spacing_;
    if (!due || !(largest >= threshold_ || (onBreak_ && broke))) return;
    last_ = domain.iteration;
    if (gdd_) DEM::DomainFile::Save(domain, IterationFile(problem, name_, domain.iteration));
    if (vtk_) {
      const std::string path = IterationFile(problem, name_, domain.iteration, ".vtu");
      file_.Save(domain, path, {});
      collection_->Add(domain.time, path);
    }
    log_.Print("%lld\t%.17g\t%.17g\t%zu\n", static_cast<long long>(domain.iteration), domain.time,
               largest, broken);
    log_.Flush();
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    broken_ = problem.Domain().BrokenBondCount(); // removed bonds are no break
  }

private:
  std::string name_;
  double threshold_ = 0.9;
  bool onBreak_ = true, gdd_ = true, vtk_ = true;
  int spacing_ = 1000;
  std::int64_t last_ = -1;
  std::size_t broken_ = 0;
  DEM::VtkFile file_;
  std::unique_ptr<DEM::VtkCollection> collection_;
  TableFile log_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(SaveOnEvent, "SaveOnEvent", ({}),
                       "Snapshots (.gdd, .vtu) when a bond nears its failure stress or breaks, "
                       "with a minimum spacing (the thesis's crisis sampling, §4.4.1)",
                       (attributeSpecs))

} // namespace Plugins
