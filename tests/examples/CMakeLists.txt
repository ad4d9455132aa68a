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

# The calibration examples (examples/dynamics, fracture, inertia), run by their python scripts
# on small samples with --check: each exits 1 when its figures leave the stated tolerances.
# They need /usr/bin/python3 with numpy and matplotlib (Debian python3-numpy,
# python3-matplotlib).
find_program(GRANOO_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GRANOO_PYTHON3)
  execute_process(COMMAND ${GRANOO_PYTHON3} -c "import numpy, matplotlib"
                  RESULT_VARIABLE _granoo_python_modules OUTPUT_QUIET ERROR_QUIET)
endif()
if(GRANOO_PYTHON3 AND _granoo_python_modules EQUAL 0)
  set(_calib ${CMAKE_CURRENT_BINARY_DIR}/calibration)
  # 2000-element cylinder (0.02 x 0.0025 m): tension first-mode period (FFT of the free face)
  # against 4 L sqrt(rho/E) and the shock wave speed against sqrt(E/rho), E, rho of the sample
  # itself, within 2% (the 10,000-element figures of examples/dynamics/README.md are within
  # 1%).
  add_test(NAME examples.dynamics.tension_and_shock
    COMMAND ${GRANOO_PYTHON3} ${_examples}/dynamics/dynamics.py --count 2000 --periods 8
            --modes tension,shock --tolerance 0.02 --check --out ${_calib}/dynamics)
  # 1000-element cylinder, static incremental failure in tension and torsion: the crack plane
  # at 90 +- 15 degrees to the axis in tension and 45 +- 15 degrees in torsion.
  add_test(NAME examples.fracture.crack_angles
    COMMAND ${GRANOO_PYTHON3} ${_examples}/fracture/fracture.py --count 1000
            --tests tension,torsion --angle-tolerance 15 --check angles
            --out ${_calib}/fracture)
  # 1000-element cylinder and box, one elastic solve each: the beams along the axis in the
  # box's outer tensile layer carry, per unit of F.10's nominal bending stress, the mean
  # sigma_I of the cylinder's axial beams per unit of eq 3.26's tension stress, within 5%
  # (+0.3% measured; -4.5% to +1.2% on four 10,000-element seeds, examples/fracture/README.md).
  add_test(NAME examples.fracture.bending_stress
    COMMAND ${GRANOO_PYTHON3} ${_examples}/fracture/stress_tail.py --count 1000
            --tolerance 0.05 --check --out ${_calib}/stress_tail)
  # Chains of 5 and 20 spheres (Appendix E): at N = 20 the tension period and the torsion
  # period with the inertia-equivalent density within 1% of theory, the mass-equivalent
  # torsion period within 1% of sqrt(12/15) x theory.
  add_test(NAME examples.inertia.chain
    COMMAND ${GRANOO_PYTHON3} ${_examples}/inertia/inertia.py --counts 5,20 --check
            --tolerance 0.01 --out ${_calib}/inertia)
  set_tests_properties(examples.dynamics.tension_and_shock examples.fracture.crack_angles
                       examples.fracture.bending_stress examples.inertia.chain
                       PROPERTIES LABELS examples TIMEOUT 300
                       ENVIRONMENT GRANOO_BUILD_DIR=${PROJECT_BINARY_DIR})
  # The beam-theory references of the quasi-static and dynamic examples (Timoshenko cantilever
  # in finite elements) against independent closed forms (beam_theory_test.py states them).
  add_test(NAME examples.beam_theory
    COMMAND ${GRANOO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/beam_theory_test.py)
  set_tests_properties(examples.beam_theory PROPERTIES LABELS examples TIMEOUT 60)
endif()
