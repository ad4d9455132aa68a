# End-to-end tests of the examples (examples/): each runs a CMake script driver whose checks are
# assertions on the exit codes, results.json (string(JSON)) and Sensors.txt.
if(NOT TARGET granoo OR NOT TARGET cooker)
  return()
endif()
set(_examples ${PROJECT_SOURCE_DIR}/examples)
set(_tools -DGRANOO=$<TARGET_FILE:granoo> -DCOOKER=$<TARGET_FILE:cooker>)

# examples/tension/Tension.inp on a ~1000-element lattice cylinder: E_M and nu_M, static
# equilibrium, linearity (half the load) and convergence (1.5 x the iterations).
set(_work ${CMAKE_CURRENT_BINARY_DIR}/tension)
foreach(_step cook elastic linearity convergence)
  add_test(NAME examples.tension.${_step}
    COMMAND ${CMAKE_COMMAND} ${_tools} -DINPUT=${_examples}/tension/Tension.inp
            -DWORK=${_work} -DSTEP=${_step} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunTension.cmake)
endforeach()
set_tests_properties(examples.tension.cook PROPERTIES FIXTURES_SETUP examples_tension_sample)
set_tests_properties(examples.tension.elastic PROPERTIES
  FIXTURES_REQUIRED examples_tension_sample FIXTURES_SETUP examples_tension_base)
set_tests_properties(examples.tension.linearity examples.tension.convergence PROPERTIES
  FIXTURES_REQUIRED "examples_tension_sample;examples_tension_base")

# examples/tension/plot.sh makes its three figures from the elastic step's Sensors.txt
# (granoo-plot exits non-zero on a missing column or a failed PNG; tests/output checks the PNGs).
add_test(NAME examples.tension.plots
  COMMAND sh ${_examples}/tension/plot.sh ${CMAKE_CURRENT_BINARY_DIR}/tension/base)
set_tests_properties(examples.tension.plots PROPERTIES
  ENVIRONMENT GRANOO_PLOT=${PROJECT_BINARY_DIR}/bin/granoo-plot
  FIXTURES_REQUIRED "examples_tension_sample;examples_tension_base"
  LABELS examples TIMEOUT 60)

# examples/tension/thesis/Tension.inp (the thesis's B.8 file): with a physical load it runs to
# the end; with the printed 1.e9 N it is read and started, then Check3D stops it.
set(_work ${CMAKE_CURRENT_BINARY_DIR}/thesis_tension)
foreach(_step cook physical as_printed)
  add_test(NAME examples.thesis_tension.${_step}
    COMMAND ${CMAKE_COMMAND} ${_tools} -DINPUT=${_examples}/tension/thesis/Tension.inp
            -DWORK=${_work} -DSTEP=${_step}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/RunThesisTension.cmake)
endforeach()
set_tests_properties(examples.thesis_tension.cook PROPERTIES
  FIXTURES_SETUP examples_thesis_sample)
set_tests_properties(examples.thesis_tension.physical examples.thesis_tension.as_printed
  PROPERTIES FIXTURES_REQUIRED examples_thesis_sample)

# examples/custom-plugin built as an outside project (find_package) against this build tree and
# against an install of it, run on a hanging spring chain: the user plugin ApplyGravity must
# give the hand-computed sag.
foreach(_tree build_tree install_tree)
  set(_install OFF)
  if(_tree STREQUAL "install_tree")
    set(_install ON)
  endif()
  add_test(NAME examples.custom_plugin.${_tree}
    COMMAND ${CMAKE_COMMAND} -DGRANOO_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE=${_examples}/custom-plugin -DCOOKER=$<TARGET_FILE:cooker>
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/custom_plugin_${_tree} -DINSTALL=${_install}
            -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/RunCustomPlugin.cmake)
endforeach()

set_tests_properties(
  examples.tension.cook examples.tension.elastic examples.tension.linearity
  examples.tension.convergence examples.thesis_tension.cook examples.thesis_tension.physical
  examples.thesis_tension.as_printed examples.custom_plugin.build_tree
  examples.custom_plugin.install_tree
  PROPERTIES LABELS examples TIMEOUT 120)
