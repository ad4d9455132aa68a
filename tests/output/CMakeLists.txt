# End-to-end tests of the outputs: SaveVTK / granoo export (read by VTK's Python reader), SaveHDF5
# (h5py), granoo-plot and granoo render, on one small run (check_output.py describes each step).
if(NOT TARGET granoo OR NOT TARGET cooker)
  return()
endif()
find_program(GRANOO_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GRANOO_SYSTEM_PYTHON)
  message(STATUS "tests/output: no /usr/bin/python3, the output tests are not added")
  return()
endif()
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_tests)
foreach(_step run vtk export hdf5 crash plot render)
  add_test(NAME output.${_step}
    COMMAND ${GRANOO_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_output.py ${_step}
            --granoo $<TARGET_FILE:granoo> --cooker $<TARGET_FILE:cooker>
            --plot ${PROJECT_BINARY_DIR}/bin/granoo-plot
            --input ${CMAKE_CURRENT_SOURCE_DIR}/Output.inp --work ${_work})
  list(APPEND _tests output.${_step})
endforeach()
set_tests_properties(output.run PROPERTIES FIXTURES_SETUP output_run)
set_tests_properties(output.vtk output.export output.hdf5 output.crash output.plot output.render
  PROPERTIES
  FIXTURES_REQUIRED output_run)
set_tests_properties(${_tests} PROPERTIES LABELS output TIMEOUT 120 SKIP_RETURN_CODE 77)
