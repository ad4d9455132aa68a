granoo_add_test(test_BeamLaw SOURCES test_BeamLaw.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_BondUpdate SOURCES test_BondUpdate.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_Damping SOURCES test_Damping.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_GaugeSection SOURCES test_GaugeSection.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_TensionSpecimen SOURCES test_TensionSpecimen.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_SubsurfaceDamage SOURCES test_SubsurfaceDamage.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_DomainFile SOURCES test_DomainFile.cpp DEPENDS GranOO::DEM)

# DEM::ComputeProblem and its input errors, with test-only plugins (ComputeProblemSupport.cpp);
# the .inp fixtures are in data/inputs.
granoo_add_test(test_ComputeProblem
  SOURCES test_ComputeProblem.cpp test_InputErrors.cpp ComputeProblemSupport.cpp
  DEPENDS GranOO::DEM GranOO::Run)
granoo_add_test(test_Dynamics SOURCES test_Dynamics.cpp DEPENDS GranOO::DEM)

# End-to-end tests of the granoo executable: exit code and output are both checked by
# CheckCommand.cmake. The sample is the committed data/chain_v1.gdd (4 spheres, 3 bonds of which
# 1 broken, sets xMin and xMax, iteration 42).
if(TARGET granoo)
  set(_granoo_chain ${CMAKE_CURRENT_SOURCE_DIR}/data/chain_v1.gdd)
  set(_granoo_inputs ${CMAKE_CURRENT_SOURCE_DIR}/data/inputs)
  # granoo_cli_test(<name> RC <code> ARGS <granoo arguments...> EXPECT <regex>...
  #                 [PROGRAM <other command>] [REJECT <regex>] [SETUP <fixture>] [REQUIRES <fixture>])
  function(granoo_cli_test name)
    cmake_parse_arguments(_CLI "" "RC;PROGRAM;REJECT;SETUP;REQUIRES" "EXPECT;ARGS" ${ARGN})
    if(NOT _CLI_PROGRAM)
      set(_CLI_PROGRAM $<TARGET_FILE:granoo>)
    endif()
    set(_cli_defines -DEXPECT_RC=${_CLI_RC})
    if(DEFINED _CLI_REJECT)
      list(APPEND _cli_defines "-DREJECT=${_CLI_REJECT}")
    endif()
    set(_cli_n 0)
    foreach(_cli_regex IN LISTS _CLI_EXPECT)
      math(EXPR _cli_n "${_cli_n} + 1")
      list(APPEND _cli_defines "-DEXPECT${_cli_n}=${_cli_regex}")
    endforeach()
    add_test(NAME granoo.cli.${name}
             COMMAND ${CMAKE_COMMAND} ${_cli_defines}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckCommand.cmake --
                     ${_CLI_PROGRAM} ${_CLI_ARGS}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    if(_CLI_SETUP)
      set_tests_properties(granoo.cli.${name} PROPERTIES FIXTURES_SETUP ${_CLI_SETUP})
    endif()
    if(_CLI_REQUIRES)
      set_tests_properties(granoo.cli.${name} PROPERTIES FIXTURES_REQUIRED ${_CLI_REQUIRES})
    endif()
  endfunction()

  granoo_cli_test(help RC 0 ARGS --help
    EXPECT "usage: granoo <command>" "info FILE.gdd" "dump FILE.gdd" "plugins")
  granoo_cli_test(run_help RC 0 ARGS run --help
    EXPECT "usage: granoo run FILE.inp" "-D name=value")
  granoo_cli_test(info_json RC 0 ARGS info ${_granoo_chain} --json
    EXPECT "\"elements\": 4," "\"bonds\": 3," "\"broken_bonds\": 1,"
           "\"sets\": {\"Global\": 4, \"xMax\": 1, \"xMin\": 1}" "\"iteration\": 42")
  granoo_cli_test(info_text RC 0 ARGS info ${_granoo_chain}
    EXPECT "elements: +4" "bonds: +3 \\(1 broken\\)")
  granoo_cli_test(dump_csv RC 0 ARGS dump ${_granoo_chain}
    EXPECT "id,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,radius,mass,sets\n0,0,0,0,1,"
           "\n3,0.003,[^\n]*,xMax\n")
  granoo_cli_test(dump_bonds_json RC 0 ARGS dump ${_granoo_chain} --bonds --json
    EXPECT "\"type\": \"Beam\"" "\"type\": \"Spring\"" "\"id\": 2, \"first\": 2, \"second\": 3, \"type\": \"Plain\", \"broken\": true")
  granoo_cli_test(plugins_markdown RC 0 ARGS plugins --markdown
    EXPECT "^# Plugin reference\n" "\n## [A-Za-z]")
  # A whole run with the standard plugins; OutDir cli_run_results is relative to the working
  # directory (this build folder), -D overrides the iteration count.
  granoo_cli_test(run RC 0 ARGS run ${_granoo_inputs}/cli_run.inp -D iterations=3
    EXPECT "3 iterations of" REJECT "granoo: error" SETUP granoo_cli_run)
  granoo_cli_test(run_results RC 0 PROGRAM ${CMAKE_COMMAND}
    ARGS -E cat ${CMAKE_CURRENT_BINARY_DIR}/cli_run_results/results.json
    EXPECT "^{\n  \"" "\n}\n$" REQUIRES granoo_cli_run)
  granoo_cli_test(run_quiet RC 0 ARGS run ${_granoo_inputs}/cli_run.inp --quiet --threads 1 -Dout=cli_run_quiet
    EXPECT "^$")
  # --check: everything read and checked, nothing run or written.
  granoo_cli_test(run_check RC 0 ARGS run ${_granoo_inputs}/cli_run.inp -Dout=cli_run_check
    --check EXPECT "cli_run.inp: no error found" REJECT "iterations of")
  granoo_cli_test(run_check_writes_nothing RC 1 PROGRAM ${CMAKE_COMMAND}
    ARGS -E cat ${CMAKE_CURRENT_BINARY_DIR}/cli_run_check/results.json EXPECT "Error")
  set_tests_properties(granoo.cli.run_check_writes_nothing PROPERTIES DEPENDS granoo.cli.run_check)
  granoo_cli_test(run_check_error RC 1 ARGS run ${_granoo_inputs}/unknown_plugin.inp --check
    EXPECT "granoo: error: [^\n]*unknown_plugin.inp:[0-9]+: ")
  # Errors: exit code 1 and the message naming file, line and item.
  granoo_cli_test(run_error RC 1 ARGS run ${_granoo_inputs}/unknown_element.inp
    EXPECT "granoo: error: [^\n]*unknown_element.inp:3: <ComputeProblme> unknown element"
           "did you mean 'ComputeProblem'")
  granoo_cli_test(info_missing_file RC 1 ARGS info ${CMAKE_CURRENT_BINARY_DIR}/nowhere.gdd
    EXPECT "granoo: error: [^\n]*nowhere.gdd")
  # The subcommands parse with Util::CommandLine: a misspelt option gets a suggestion, a
  # second file is refused.
  granoo_cli_test(dump_misspelt_option RC 1 ARGS dump ${_granoo_chain} --jsn
    EXPECT "unknown option '--jsn'" "did you mean '--json'" "granoo dump --help")
  granoo_cli_test(info_two_files RC 1 ARGS info ${_granoo_chain} ${_granoo_chain}
    EXPECT "unexpected argument")
  granoo_cli_test(unknown_command RC 1 ARGS inof
    EXPECT "granoo: error: unknown command 'inof'" "did you mean 'info'")
endif()

# The standard plugins library (plugins/), run through DEM::ComputeProblem on tiny samples.
granoo_add_test(test_Plugins
  SOURCES test_PluginsPreProcessing.cpp test_PluginsProcessing.cpp test_PluginsPostProcessing.cpp
          test_PluginsSupport.cpp
  DEPENDS GranOO::Plugins)
granoo_add_test(test_Contact SOURCES test_Contact.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_PairLaws SOURCES test_PairLaws.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_CouetteDrag SOURCES test_CouetteDrag.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_BondClusters SOURCES test_BondClusters.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_Friction SOURCES test_Friction.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_Periodicity SOURCES test_Periodicity.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_ExternalSurface SOURCES test_ExternalSurface.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_DiscreteDomain SOURCES test_DiscreteDomain.cpp DEPENDS GranOO::DEM)
granoo_add_test(test_Stability SOURCES test_Stability.cpp DEPENDS GranOO::Plugins)
granoo_add_test(test_ParallelDeterminism SOURCES test_ParallelDeterminism.cpp
                DEPENDS GranOO::Plugins)
# Checkpoint and restart of runs of the granoo executable, killed and restarted.
if(TARGET granoo)
  granoo_add_test(test_Checkpoint SOURCES test_Checkpoint.cpp
                  DEPENDS GranOO::DEM ${HDF5_C_LIBRARIES})
  target_include_directories(test_Checkpoint SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_compile_definitions(test_Checkpoint PRIVATE GRANOO_EXECUTABLE="$<TARGET_FILE:granoo>")
  add_dependencies(test_Checkpoint granoo)
endif()
# Regression against beam theory (cantilever statics, 1D chain periods, helical spring):
# simulations driven through the core API.
granoo_add_test(test_BeamTheory SOURCES test_BeamTheory.cpp DEPENDS GranOO::DEM)
# Static equilibrium (Newton on the exact beam law) and displacement-driven rupture.
granoo_add_test(test_StaticSolver SOURCES test_StaticSolver.cpp DEPENDS GranOO::DEM)
