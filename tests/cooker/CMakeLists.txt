# The sample cooker (apps/cooker) and the sample metrics of libDEM (thesis §3.3).
granoo_add_test(test_GeodesicSphere SOURCES test_GeodesicSphere.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_FabricAnisotropy SOURCES test_FabricAnisotropy.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_SampleMetrics SOURCES test_SampleMetrics.cpp DEPENDS granoo_cooker_core)
# Cooks 3000-element samples with both methods (about a minute on 2 cores).
granoo_add_test(test_CookedSamples SOURCES test_CookedSamples.cpp DEPENDS granoo_cooker_core)

# The executable, run by popen from the test's build folder.
granoo_add_test(test_CookerCommand SOURCES test_CookerCommand.cpp DEPENDS)
target_compile_definitions(test_CookerCommand PRIVATE COOKER_PATH="$<TARGET_FILE:cooker>")
add_dependencies(test_CookerCommand cooker)
if(TARGET granoo)
  target_compile_definitions(test_CookerCommand PRIVATE GRANOO_PATH="$<TARGET_FILE:granoo>")
  add_dependencies(test_CookerCommand granoo)
endif()
# A periodic block under uniaxial strain against the oedometric modulus of a bounded box's
# E_M and nu_M (two cooked samples of ~5000 elements and two static solutions).
granoo_add_test(test_Oedometric SOURCES test_Oedometric.cpp DEPENDS granoo_cooker_core)
