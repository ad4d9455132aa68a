granoo_add_library(granoo_dem DEM
  SOURCES
    src/BondUpdate.cpp
    src/ContactUpdate.cpp
    src/ComputeProblem.cpp
    src/CriticalTimeStep.cpp
    src/DiscreteDomain.cpp
    src/DomainFile.cpp
    src/EquivalentCylinder.cpp
    src/FabricAnisotropy.cpp
    src/GeodesicSphere.cpp
    src/Handles.cpp
    src/NeighbourGrid.cpp
    src/SampleMetrics.cpp
    src/StaticFailure.cpp
    src/StaticSolver.cpp
    src/TensionElasticity.cpp
    src/VelocityVerlet.cpp
  PUBLIC_DEPENDS
    GranOO::Geometrical GranOO::Util Boost::serialization Boost::iostreams
    $<$<BOOL:${OpenMP_CXX_FOUND}>:OpenMP::OpenMP_CXX>)
