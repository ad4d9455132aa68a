// CalculusInfo: prints and records the run information (thesis Appendix B.5): wall and CPU time,
// iterations, elements, bonds, broken bonds, cost per element-step, compiler, operating system
// and OpenMP threads. The clock starts when the plugins are initialised, just before the
// PreProcessing sequence.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

#include <chrono>
#include <ctime>

#include <sys/utsname.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace Plugins {
namespace {

std::string OperatingSystem() {
  utsname name{};
  if (uname(&name) != 0) return "unknown";
  return std::string(name.sysname) + " " + name.release + " " + name.machine;
}

std::string Compiler() {
#if defined(__clang__)
  return std::string("clang ") + __VERSION__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

int OpenMpThreads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

class CalculusInfo final : public DEM::PlugIn {
public:
  void Init(DEM::ComputeProblem& problem) override {
    (void)problem;
    wallStart_ = std::chrono::steady_clock::now();
    cpuStart_ = std::clock();
  }

  void Run(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
    const double cpu = static_cast<double>(std::clock() - cpuStart_) / CLOCKS_PER_SEC;
    const double elementSteps =
        static_cast<double>(domain.iteration) * static_cast<double>(domain.ElementCount());
    problem.SetResult("wall_time_s", wall);
    problem.SetResult("cpu_time_s", cpu);
    problem.SetResult("iterations", static_cast<double>(domain.iteration));
    problem.SetResult("elements", static_cast<double>(domain.ElementCount()));
    problem.SetResult("bonds", static_cast<double>(domain.BondCount()));
    problem.SetResult("broken_bonds", static_cast<double>(domain.BrokenBondCount()));
    if (elementSteps > 0.) problem.SetResult("ns_per_element_step", 1e9 * wall / elementSteps);
    problem.SetResult("compiler", Compiler());
    problem.SetResult("os", OperatingSystem());
    problem.SetResult("openmp_threads", static_cast<double>(OpenMpThreads()));
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info)
          << "CalculusInfo: " << domain.iteration << " iterations of " << domain.ElementCount()
          << " elements in " << Text(wall) << " s wall (" << Text(cpu) << " s CPU, "
          << OpenMpThreads() << " OpenMP threads)"
          << (elementSteps > 0. ? ", " + Text(1e9 * wall / elementSteps) + " ns per element-step"
                                : std::string());
  }

private:
  std::chrono::steady_clock::time_point wallStart_;
  std::clock_t cpuStart_ = 0;
};

} // namespace

GRANOO_REGISTER_PLUGIN(CalculusInfo, "CalculusInfo", ({"CalculusInfo3D"}),
                       "Prints and records the run information: times, sizes, ns per "
                       "element-step, compiler, OS, threads", ({}))

} // namespace Plugins
