// IntegrateAccelerationLinear (IntegrateAccelerationLinear3D): velocity Verlet on the linear
// velocities and positions (thesis eqs 2.1-2.3), see DEM::VelocityVerlet.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"

namespace Plugins {
namespace {

class IntegrateAccelerationLinear final : public DEM::PlugIn {
public:
  void Run(DEM::ComputeProblem& problem) override {
    DEM::VelocityVerlet::IntegrateLinear(problem.Domain());
  }
};

} // namespace

GRANOO_REGISTER_PLUGIN(IntegrateAccelerationLinear, "IntegrateAccelerationLinear",
                       ({"IntegrateAccelerationLinear3D"}),
                       "Velocity Verlet on the linear velocities and positions (eqs 2.1-2.3)", ({}))

} // namespace Plugins
