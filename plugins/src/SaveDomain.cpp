// SaveDomain (SaveDomain3D): writes the domain to OutDir/<Name>_<iteration>.gdd (thesis §2.4.2),
// the iteration zero-padded to 8 digits so that the files sort in time order. With
// IterLoop="100" it saves every 100 iterations.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/PlugIn.hpp"

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Name", "string", "Domain", "", "file name prefix: OutDir/<Name>_<iteration>.gdd"},
    {"Compress", "bool", "no", "", "gzip the file (DomainFile detects it when loading)"},
    {"Text", "bool", "no", "",
     "the text encoding (readable, portable, about five times larger) instead of binary"},
};

class SaveDomain final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    name_ = ReadFilePrefix(element, attributeSpecs, "Name");
    compression_ = ReadBool(element, attributeSpecs, "Compress")
                       ? DEM::DomainFile::Compression::Gzip
                       : DEM::DomainFile::Compression::None;
    encoding_ = ReadBool(element, attributeSpecs, "Text") ? DEM::DomainFile::Encoding::Text
                                                          : DEM::DomainFile::Encoding::Binary;
  }

  void Run(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    DEM::DomainFile::Save(domain, IterationFile(problem, name_, domain.iteration), compression_,
                          nullptr, encoding_);
  }

  // gzip keeps about 0.15 of a text file and 0.8 of a binary one (a cooked 30,000-element
  // sample): 0.3 and 0.9 are kept.
  double OutputBytesPerRun(const DEM::ComputeProblem& problem) const override {
    const double plain = DEM::DomainFile::EstimatedSize(problem.Domain(), encoding_,
                                                        DEM::DomainFile::Estimate::Running);
    if (compression_ == DEM::DomainFile::Compression::None) return plain;
    return (encoding_ == DEM::DomainFile::Encoding::Text ? 0.3 : 0.9) * plain;
  }

private:
  std::string name_;
  DEM::DomainFile::Compression compression_ = DEM::DomainFile::Compression::None;
  DEM::DomainFile::Encoding encoding_ = DEM::DomainFile::Encoding::Binary;
};

} // namespace

GRANOO_REGISTER_PLUGIN(SaveDomain, "SaveDomain", ({"SaveDomain3D"}),
                       "Writes the domain to OutDir/<Name>_<iteration>.gdd", (attributeSpecs))

} // namespace Plugins
