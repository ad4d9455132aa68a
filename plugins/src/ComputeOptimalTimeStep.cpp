// ComputeOptimalTimeStep (ComputeOptimalTimeStep3D): dt = Ratio * min_i sqrt(M_i / K_i)
// (thesis eq 4.13, GAP-21), the minimum taken by DEM::CriticalTimeStep.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

#include <cmath>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Ratio", "double", "0.14", "",
     "dt / min sqrt(M/K), the 1/k of thesis eq 4.13 (k >= 2 pi gives Ratio <= 0.159); in (0, 2)"},
};

class ComputeOptimalTimeStep final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    ratio_ = ReadDouble(element, attributeSpecs, "Ratio");
    // Velocity Verlet on one spring-mass is stable for dt sqrt(K/M) < 2: Ratio >= 2 is unstable
    // for the stiffest element even before its neighbours couple in.
    Require(ratio_ > 0. && ratio_ < 2., element, "Ratio",
            "the time step ratio must lie in (0, 2), not " + Text(ratio_),
            "the thesis uses 0.14 (Appendix B.8); above 2 velocity Verlet is unstable");
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    if (domain.ElementCount() == 0)
      throw Util::Error("the domain has no element, so there is no critical time step", {},
                        "check the <SampleFile> (granoo info FILE.gdd counts its elements)");
    const double critical = DEM::CriticalTimeStep::Compute(domain);
    if (!std::isfinite(critical))
      throw Util::Error("no bond has a stiffness, so there is no critical time step",
                        {}, "run ConvertBondToBeam or ConvertBondToSpring before "
                            "ComputeOptimalTimeStep in <PreProcessing>, or give TimeStep in "
                            "<ComputeProblem>");
    const double previous = domain.timeStep;
    domain.timeStep = ratio_ * critical;
    if (!problem.Quiet()) {
      Util::Log(Util::Logger::Level::Info)
          << "ComputeOptimalTimeStep: min sqrt(M/K) = " << Text(critical) << " s, dt = "
          << Text(ratio_) << " x " << Text(critical) << " = " << Text(domain.timeStep) << " s";
      if (previous > 0. && previous != domain.timeStep)
        Util::Log(Util::Logger::Level::Info)
            << "ComputeOptimalTimeStep: replaces the time step " << Text(previous) << " s";
    }
  }

private:
  double ratio_ = 0.;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ComputeOptimalTimeStep, "ComputeOptimalTimeStep",
                       ({"ComputeOptimalTimeStep3D"}),
                       "Sets the time step to Ratio x the critical step min sqrt(M/K) (eq 4.13)",
                       (attributeSpecs))

} // namespace Plugins
