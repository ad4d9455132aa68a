granoo_add_library(granoo_dem DEM
  SOURCES
    src/BeamLaw.cpp
    src/BondClusters.cpp
    src/BondLaw.cpp
    src/BondUpdate.cpp
    src/ContactLaw.cpp
    src/HertzContact.cpp
    src/LinearSpringContact.cpp
    src/ContactUpdate.cpp
    src/ContinuousContact.cpp
    src/CoulombFriction.cpp
    src/CouetteDrag.cpp
    src/ComputeProblem.cpp
    src/CriticalTimeStep.cpp
    src/DiscreteDomain.cpp
    src/DomainFile.cpp
    src/EquivalentCylinder.cpp
    src/GaugeSection.cpp
    src/DamageProfile.cpp
    src/ExternalSurface.cpp
    src/FabricAnisotropy.cpp
    src/GeodesicSphere.cpp
    src/Handles.cpp
    src/NeighbourGrid.cpp
    src/PeriodicBox.cpp
    src/SampleMetrics.cpp
    src/LawParameters.cpp
    src/SpringLaw.cpp
    src/StateRecord.cpp
    src/StaticFailure.cpp
    src/StaticSolver.cpp
    src/StorageBytes.cpp
    src/SubsurfaceDamage.cpp
    src/TensionElasticity.cpp
    src/TensionSpecimen.cpp
    src/VelocityVerlet.cpp
    src/VtkCollection.cpp
    src/VtkFile.cpp
  PUBLIC_DEPENDS
    GranOO::Geometrical GranOO::Util Boost::serialization Boost::iostreams
    $<$<BOOL:${OpenMP_CXX_FOUND}>:OpenMP::OpenMP_CXX>
  PRIVATE_DEPENDS ZLIB::ZLIB)
# The angular step's vectorised loop and its scalar remainder must round alike wherever the
# blocks of the threads begin (tests/dem/test_ParallelDeterminism.cpp): no contraction into
# fused multiply-adds in that file.
set_source_files_properties(src/VelocityVerlet.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
