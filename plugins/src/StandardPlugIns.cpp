#include "GranOO/Plugins/StandardPlugIns.hpp"

namespace Plugins {

std::vector<std::string> StandardPlugInNames() {
  return {"ApplyBondLoad",          "ApplyBoundaryCondition",
          "ApplyContactLoad",       "ApplyCouetteDrag",
          "ApplyLoad",              "ApplyLocalDamping",
          "ApplyTopWall",
          "CalculusInfo",           "Check",
          "ComputeElasticProperties", "ComputeOptimalTimeStep",
          "CreatePlane",            "DetectSurface",          "DetectWear",
          "DriveAbrasives",
          "ConvertBondToBeam",      "ConvertBondToSpring",
          "IntegrateAccelerationAngular", "IntegrateAccelerationLinear",
          "MeasureSubsurfaceDamage",
          "ResetLoad",              "SaveDomain",
          "SaveHDF5",               "SaveOnEvent",            "SaveVTK",
          "SetDensity",             "SetMaterial",
          "SetPeriodicity",
          "SetVelocity",
          "SolveStatic",
          "UpdateDiscreteShape",
          "WriteBrokenBonds",
          "WriteSensors"};
}

} // namespace Plugins
