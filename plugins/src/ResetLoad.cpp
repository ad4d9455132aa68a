// ResetLoad (ResetLoad3D): zeroes the force and torque accumulators of every element.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"

namespace Plugins {
namespace {

class ResetLoad final : public DEM::PlugIn {
public:
  void Run(DEM::ComputeProblem& problem) override {
    DEM::ElementArrays& e = problem.Domain().Elements();
    e.force.Fill(0.);
    e.torque.Fill(0.);
  }
};

} // namespace

GRANOO_REGISTER_PLUGIN(ResetLoad, "ResetLoad", ({"ResetLoad3D"}),
                       "Zeroes the forces and torques on the elements", ({}))

} // namespace Plugins
