# Builds examples/custom-plugin (its own CMake project: my-granoo = the thesis's Main.cpp + the
# user plugin ApplyGravity + the user bond law HardeningSpring + GranOO's standard plugins)
# against a GranOO build tree, then runs its Gravity.inp on a chain and checks the plugin's and
# the law's physical effect:
#   cmake -DGRANOO_DIR=<GranOO build dir> -DSOURCE=<examples/custom-plugin> -DCOOKER=<cooker>
#         -DWORK=<dir> [-DGENERATOR=<generator>] [-DCXX=<compiler>] [-DINSTALL=ON]
#         -P RunCustomPlugin.cmake
# With INSTALL=ON the build tree is first installed into WORK/prefix and the example is built
# against that install tree instead (find_package through CMAKE_PREFIX_PATH).
#
# The chain: 5 spheres of radius r = 1 mm along x (cooker chain), density 2201 kg/m^3, so each
# has the mass m = 2201 x 4/3 pi r^3 = 9.219527240734847e-06 kg; 4 springs k = 1000 N/m; the top
# sphere (xMax) clamped, gravity g = 9.81 m/s^2 along -X. In static equilibrium the spring j-th
# from the free end carries j m g, so with n = 4 free spheres the free end (xMin) sinks by
#   delta = m g (1 + 2 + 3 + 4) / k = 10 m g / k = 9.044356223160885e-07 m,
# the clamped sphere receives -(n + 1) m g = -4.5221781115804425e-04 N (its reaction is the
# whole weight), and the springs store U = (m g)^2 (1 + 4 + 9 + 16) / (2 k)
# = 1.2270056923714e-10 J, half the work of the weight, W = 2 U (Clapeyron).
include(${CMAKE_CURRENT_LIST_DIR}/ExampleChecks.cmake)

set(build ${WORK}/build)
file(REMOVE_RECURSE ${build} ${WORK}/run ${WORK}/prefix)
file(MAKE_DIRECTORY ${WORK}/run)
if(INSTALL)
  granoo_run("installing GranOO into ${WORK}/prefix" ${CMAKE_COMMAND} --install ${GRANOO_DIR}
             --prefix ${WORK}/prefix)
  set(configure ${CMAKE_COMMAND} -S ${SOURCE} -B ${build} -DCMAKE_PREFIX_PATH=${WORK}/prefix)
else()
  set(configure ${CMAKE_COMMAND} -S ${SOURCE} -B ${build} -DGranOO_DIR=${GRANOO_DIR})
endif()
if(GENERATOR)
  list(APPEND configure -G ${GENERATOR})
endif()
if(CXX)
  list(APPEND configure -DCMAKE_CXX_COMPILER=${CXX})
endif()
granoo_run("configuring examples/custom-plugin" ${configure})
granoo_run("building my-granoo" ${CMAKE_COMMAND} --build ${build})

set(program ${build}/my-granoo)
# The executable knows the standard plugins and its own.
execute_process(COMMAND ${program} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "0")
  granoo_fail("my-granoo --help failed (exit ${rc}):\n${out}${err}")
endif()

granoo_run("cooking the chain" ${COOKER} chain --count 5 --radius 1e-3
           --out ${WORK}/run/chain.gdd)
# Runs Gravity.inp with the given hardening h [1/m^2] into WORK/run/<name>; sets the last
# free-end displacement, support force, spring energy and work of the weight in the caller.
function(run_chain name hardening)
  execute_process(COMMAND ${program} ${SOURCE}/Gravity.inp -D sample=${WORK}/run/chain.gdd
                          -D out=${WORK}/run/${name} -D hardening=${hardening} --threads 1
                  WORKING_DIRECTORY ${WORK}/run
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "0")
    granoo_fail("my-granoo Gravity.inp (hardening ${hardening}) failed (exit ${rc}):\n${out}${err}")
  endif()
  set(sensors ${WORK}/run/${name}/Sensors.txt)
  granoo_sensor_last(${sensors} "xMin_DisplacementX[m]" value)
  set(delta ${value} PARENT_SCOPE)
  granoo_sensor_last(${sensors} "Support_ForceX[N]" value)
  set(support ${value} PARENT_SCOPE)
  granoo_sensor_last(${sensors} "Energy_Spring[J]" value)
  set(spring ${value} PARENT_SCOPE)
  granoo_sensor_last(${sensors} "Energy_ExternalWork[J]" value)
  set(work ${value} PARENT_SCOPE)
endfunction()

# Linear springs (hardening 0).
run_chain(Results 0)
granoo_check_close("free-end displacement [m] vs -10 m g / k" ${delta} -9.044356223160885e-07
                   1e-6)
granoo_check_close("force on the clamped sphere [N] vs -5 m g" ${support}
                   -4.5221781115804425e-04 1e-6)
granoo_check_close("spring energy [J] vs 30 (m g)^2 / (2 k)" ${spring} 1.2270056923714e-10 1e-6)
granoo_check_close("work of the weight [J] vs 2 U" ${work} 2.4540113847428e-10 1e-6)

# The user bond law with h = 1e14 /m^2: spring j carries j m g at the stretch s_j, the root of
# k s (1 + h s^2) = j m g (Newton to round-off: s_j sqrt(h) = 0.64103, 0.95040, 1.15849,
# 1.31964). The free end sinks by s_1 + ... + s_4 = 4.0695649494017e-07 m; the springs store
# sum (k s_j^2 / 2 + k h s_j^4 / 4) = 3.6535344487395e-11 J; the weight works
# m g sum_j j s_j = 1.0216395696813e-10 J (no longer 2 U: the law is not linear).
run_chain(Results-hardening 1e14)
granoo_check_close("hardening: free-end displacement [m] vs -sum s_j" ${delta}
                   -4.0695649494017e-07 1e-6)
granoo_check_close("hardening: force on the clamped sphere [N] vs -5 m g" ${support}
                   -4.5221781115804425e-04 1e-6)
granoo_check_close("hardening: spring energy [J]" ${spring} 3.6535344487395e-11 1e-6)
granoo_check_close("hardening: work of the weight [J] vs m g sum j s_j" ${work}
                   1.0216395696813e-10 1e-6)
