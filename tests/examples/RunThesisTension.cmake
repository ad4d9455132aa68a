# The thesis's Tension.inp (examples/tension/thesis/Tension.inp, thesis Appendix B.8 with the
# reconstruction fixes) on a small lattice cylinder:
#   cmake -DGRANOO=<granoo> -DCOOKER=<cooker> -DINPUT=<thesis Tension.inp> -DWORK=<dir>
#         -DSTEP=cook|physical|as_printed -P RunThesisTension.cmake
#   cook        cooks WORK/cylinder.gdd (~260 elements: the file saves the domain 100 times)
#   physical    runs it with a physical load, -D force=100 (N): it must run its 10000
#               iterations, every thesis tag and plugin name being accepted, and write the 100
#               Domain_*.gdd of SaveDomain3D IterLoop="100" (removed afterwards, ~120 MB)
#   as_printed  runs it with the printed 1.e9 N: every tag is read and the run starts, then
#               Check3D stops it (elements fly off: 1e9 N on a 5 mm cylinder is ~5e13 Pa)
include(${CMAKE_CURRENT_LIST_DIR}/ExampleChecks.cmake)

set(sample ${WORK}/cylinder.gdd)
if(STEP STREQUAL "cook")
  file(MAKE_DIRECTORY ${WORK})
  granoo_run("cooking the cylinder" ${COOKER} lattice cylinder --length 0.02 --radius 0.0025
             --count 200 --out ${sample})
  return()
endif()

# OutDir="Results" is relative to the current directory: each step runs in its own.
set(dir ${WORK}/${STEP})
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(run ${GRANOO} run ${INPUT} -D sample=${sample} --threads 1)

if(STEP STREQUAL "physical")
  execute_process(COMMAND ${run} -D force=100 WORKING_DIRECTORY ${dir}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "0")
    granoo_fail("the thesis Tension.inp with -D force=100 failed (exit ${rc}):\n${out}${err}")
  endif()
  if("${out}${err}" MATCHES "warning")
    granoo_fail("the run printed a warning:\n${out}${err}")
  endif()
  granoo_json_number(${dir}/Results/results.json iterations n)
  granoo_json_number(${dir}/Results/results.json broken_bonds broken)
  if(NOT n EQUAL 10000 OR NOT broken EQUAL 0)
    granoo_fail("${n} iterations (expected 10000), ${broken} broken bonds (expected 0)")
  endif()
  file(GLOB saved ${dir}/Results/Domain_*.gdd)
  list(LENGTH saved count)
  if(NOT count EQUAL 100 OR NOT EXISTS ${dir}/Results/Domain_00009900.gdd)
    granoo_fail("SaveDomain3D IterLoop=\"100\" wrote ${count} files, expected 100 "
                "(Domain_00000000.gdd ... Domain_00009900.gdd)")
  endif()
  # The last saved state loads back.
  granoo_run("granoo info on the last saved domain" ${GRANOO} info
             ${dir}/Results/Domain_00009900.gdd)
  file(REMOVE ${saved})
  message(STATUS "10000 iterations, 100 domains saved, 0 broken bonds")
elseif(STEP STREQUAL "as_printed")
  execute_process(COMMAND ${run} WORKING_DIRECTORY ${dir}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(all "${out}${err}")
  if(NOT rc STREQUAL "1" OR NOT all MATCHES "plugin 'Check' failed at iteration [0-9]+")
    granoo_fail("expected the printed 1.e9 N load to be stopped by Check3D (exit 1), got exit "
                "${rc}:\n${all}")
  endif()
  if(NOT all MATCHES "10000 iterations of")
    granoo_fail("the run did not start:\n${all}")
  endif()
  file(REMOVE_RECURSE ${dir}/Results)
  string(REGEX MATCH "plugin 'Check' failed at iteration [0-9]+[^\n]*" why "${all}")
  message(STATUS "as printed: ${why}")
else()
  granoo_fail("unknown STEP '${STEP}'")
endif()
