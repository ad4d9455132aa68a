// SaveVTK: writes the domain as a VTK XML unstructured grid OutDir/<Name>_<iteration>.vtu
// (DEM::VtkFile: elements as points with radius, velocity, angular velocity, displacement and
// set membership; bonds as line cells with axial force, stress ratio and broken flag) and adds
// it to the ParaView collection OutDir/<Name>.pvd with its time, so that ParaView opens the
// whole run from the .pvd. With IterLoop="1000" it saves every 1000 iterations. Each frame is
// built in one pass into a buffer kept between frames and written atomically; the .pvd is
// rewritten atomically after each frame.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/VtkCollection.hpp"
#include "GranOO/DEM/VtkFile.hpp"

#include <memory>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Name", "string", "Domain", "",
     "file name prefix: OutDir/<Name>_<iteration>.vtu and the collection OutDir/<Name>.pvd"},
    {"Bonds", "bool", "yes", "", "write the bonds as line cells"},
};

class SaveVTK final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    name_ = ReadFilePrefix(element, attributeSpecs, "Name");
    options_.bonds = ReadBool(element, attributeSpecs, "Bonds");
  }

  void Init(DEM::ComputeProblem& problem) override {
    collection_ = std::make_unique<DEM::VtkCollection>(problem.OutputPath(name_ + ".pvd"));
  }

  void SaveState(DEM::StateRecord& state) const override { collection_->SaveState(state, "pvd"); }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    Init(problem);
    collection_->Restore(state, "pvd");
  }

  void Run(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    const std::string path = IterationFile(problem, name_, domain.iteration, ".vtu");
    file_.Save(domain, path, options_);
    collection_->Add(domain.time, path);
  }

  double OutputBytesPerRun(const DEM::ComputeProblem& problem) const override {
    return DEM::VtkFile::EstimatedSize(problem.Domain(), options_);
  }

private:
  std::string name_;
  DEM::VtkFile::Options options_;
  DEM::VtkFile file_;
  std::unique_ptr<DEM::VtkCollection> collection_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(SaveVTK, "SaveVTK", ({}),
                       "Writes the domain to OutDir/<Name>_<iteration>.vtu (ParaView) and the "
                       "collection OutDir/<Name>.pvd",
                       (attributeSpecs))

} // namespace Plugins
