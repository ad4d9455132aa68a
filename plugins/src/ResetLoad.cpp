// ResetLoad (ResetLoad3D): zeroes the force and torque accumulators of every element.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/ParallelFor.hpp"
#include "GranOO/DEM/PlugIn.hpp"

namespace Plugins {
namespace {

class ResetLoad final : public DEM::PlugIn {
public:
  void Run(DEM::ComputeProblem& problem) override {
    DEM::ElementArrays& e = problem.Domain().Elements();
    double* const arrays[] = {e.force.x.data(),  e.force.y.data(),  e.force.z.data(),
                              e.torque.x.data(), e.torque.y.data(), e.torque.z.data()};
    DEM::ParallelFor(static_cast<long>(e.Size()), [&](long i) {
      for (double* a : arrays) a[i] = 0.;
    });
  }
};

} // namespace

GRANOO_REGISTER_PLUGIN(ResetLoad, "ResetLoad", ({"ResetLoad3D"}),
                       "Zeroes the forces and torques on the elements", ({}))

} // namespace Plugins
