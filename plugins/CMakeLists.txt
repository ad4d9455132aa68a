# The standard plugins (thesis §2.7, Appendix B): one plugin per src/<PluginName>.cpp, registered
# there with GRANOO_REGISTER_PLUGIN together with its attributes.
granoo_add_library(granoo_plugins Plugins
  SOURCES
    src/ApplyBondLoad.cpp
    src/ApplyContactLoad.cpp
    src/ApplyCouetteDrag.cpp
    src/ApplyTopWall.cpp
    src/ApplyBoundaryCondition.cpp
    src/ApplyLoad.cpp
    src/ApplyLocalDamping.cpp
    src/CalculusInfo.cpp
    src/Check.cpp
    src/CreatePlane.cpp
    src/DetectSurface.cpp
    src/DriveAbrasives.cpp
    src/DetectWear.cpp
    src/ComputeElasticProperties.cpp
    src/ComputeOptimalTimeStep.cpp
    src/IntegrateAccelerationAngular.cpp
    src/IntegrateAccelerationLinear.cpp
    src/MeasureSubsurfaceDamage.cpp
    src/PlugInSupport.cpp
    src/TensionTest.cpp
    src/ResetLoad.cpp
    src/SaveDomain.cpp
    src/SaveHDF5.cpp
    src/SaveOnEvent.cpp
    src/SaveVTK.cpp
    src/SetDensity.cpp
    src/SetMaterial.cpp
    src/SetPeriodicity.cpp
    src/SetVelocity.cpp
    src/SolveStatic.cpp
    src/StandardPlugIns.cpp
    src/UpdateDiscreteShape.cpp
    src/WriteBrokenBonds.cpp
    src/WriteSensors.cpp
  PUBLIC_DEPENDS
    GranOO::DEM
  PRIVATE_DEPENDS
    ${HDF5_C_LIBRARIES})
target_include_directories(granoo_plugins SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(granoo_plugins PRIVATE ${HDF5_C_DEFINITIONS})
