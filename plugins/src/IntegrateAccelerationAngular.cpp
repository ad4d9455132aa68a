// IntegrateAccelerationAngular (IntegrateAccelerationAngular3D): velocity Verlet on the angular
// velocities and orientations (thesis §2.1.2), see DEM::VelocityVerlet.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"

namespace Plugins {
namespace {

class IntegrateAccelerationAngular final : public DEM::PlugIn {
public:
  void Run(DEM::ComputeProblem& problem) override {
    DEM::VelocityVerlet::IntegrateAngular(problem.Domain());
  }
};

} // namespace

GRANOO_REGISTER_PLUGIN(IntegrateAccelerationAngular, "IntegrateAccelerationAngular",
                       ({"IntegrateAccelerationAngular3D"}),
                       "Velocity Verlet on the angular velocities and orientations (thesis §2.1.2)",
                       ({}))

} // namespace Plugins
