// ApplyBondLoad (ApplyBondLoad3D): computes the bond reactions and adds them to the elements'
// forces and torques, breaking the beams that reach their failure stress (DEM::BondUpdate).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"ComputeDeformationEnergy", "bool", "no", "",
     "refresh the strain energies (tension, bending, torsion, spring) of thesis Appendix D every run"},
    {"AllowFailure", "bool", "yes", "", "break the beams whose principal stress reaches sigma_f"},
};

class ApplyBondLoad final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    options_.computeEnergy = ReadBool(element, attributeSpecs, "ComputeDeformationEnergy");
    options_.allowFailure = ReadBool(element, attributeSpecs, "AllowFailure");
  }

  void Init(DEM::ComputeProblem& problem) override {
    broken_ = problem.Domain().BrokenBondCount();
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    DEM::BondUpdate::Apply(domain, options_);
    if (!options_.allowFailure) return;
    const std::size_t broken = domain.BrokenBondCount(); // one byte per bond: cheap
    // The first rupture is news; the following ones (a crack runs through thousands) are
    // debug output, the BrokenBonds sensor records them.
    if (broken != broken_ && !problem.Quiet())
      Util::Log(broken_ == 0 ? Util::Logger::Level::Info : Util::Logger::Level::Debug)
          << "iteration " << domain.iteration << " (t = " << Text(domain.time)
          << " s): " << (broken - broken_) << " bond(s) broke, " << broken << " broken in all";
    broken_ = broken;
  }

private:
  DEM::BondUpdate::Options options_;
  std::size_t broken_ = 0;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyBondLoad, "ApplyBondLoad", ({"ApplyBondLoad3D"}),
                       "Computes and applies the bond reactions, breaking overstressed beams",
                       (attributeSpecs))

} // namespace Plugins
