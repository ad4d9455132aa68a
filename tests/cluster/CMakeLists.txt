# Cluster::Ranks alone (one process; two under mpirun) and the two campaigns that share their
# runs among MPI ranks, against the same campaigns on one process (run_mpi_test.py). Without
# MPI the tools run locally and only the one-process test is built.
granoo_add_test(test_Ranks SOURCES test_Ranks.cpp DEPENDS granoo_cluster)
if(NOT MPI_CXX_FOUND OR NOT MPIEXEC_EXECUTABLE)
  return()
endif()
add_test(NAME mpi.ranks COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_test.py ranks
                                --mpirun ${MPIEXEC_EXECUTABLE} --ranks $<TARGET_FILE:test_Ranks>
                                --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_driver ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_test.py)
set(_common --mpirun ${MPIEXEC_EXECUTABLE} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
if(TARGET granoo-calibrate)
  add_test(NAME mpi.calibrate COMMAND /usr/bin/python3 ${_driver} calibrate ${_common}
           --calibrate $<TARGET_FILE:granoo-calibrate>
           --calibration-work ${PROJECT_BINARY_DIR}/tests/calibrate/work)
  set_tests_properties(mpi.calibrate PROPERTIES FIXTURES_REQUIRED calibrate_roundtrip)
endif()
if(TARGET granoo-lapping)
  add_test(NAME mpi.lapping_campaign COMMAND /usr/bin/python3 ${_driver} campaign ${_common}
           --lapping $<TARGET_FILE:granoo-lapping>
           --lapping-work ${PROJECT_BINARY_DIR}/tests/lapping/work)
  set_tests_properties(mpi.lapping_campaign PROPERTIES
                       FIXTURES_REQUIRED "lapping_block;lapping_campaign" TIMEOUT 600)
endif()
