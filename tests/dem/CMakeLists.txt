granoo_add_test(test_BeamLaw SOURCES test_BeamLaw.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_BondUpdate SOURCES test_BondUpdate.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_DomainFile SOURCES test_DomainFile.cpp DEPENDS GranOO::DEM)

# DEM::ComputeProblem and its input errors, with test-only plugins (ComputeProblemSupport.cpp);
# the .inp fixtures are in data/inputs.
granoo_add_test(test_ComputeProblem
  SOURCES test_ComputeProblem.cpp test_InputErrors.cpp ComputeProblemSupport.cpp
  DEPENDS GranOO::DEM)
