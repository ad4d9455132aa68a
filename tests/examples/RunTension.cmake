# The quasi-static tension example (examples/tension/Tension.inp) on a small lattice cylinder:
#   cmake -DGRANOO=<granoo> -DCOOKER=<cooker> -DINPUT=<Tension.inp> -DWORK=<dir> -DSTEP=<step>
#         -P RunTension.cmake
# STEP is one of
#   cook         cooks WORK/cylinder.gdd (cooker lattice cylinder, ~1000 elements)
#   elastic      runs the input as given (WORK/base) and checks results.json and Sensors.txt:
#                E_M finite and positive, nu_M in (0, 0.5), no broken bond; at the end of the run
#                the support's reaction balances the load and the strain energy of the bonds
#                equals the work of the load on the final displacement, U = F d / 2 (Clapeyron):
#                the run ended in static equilibrium, and E_M is the static modulus
#   linearity    runs it at half the load (WORK/half): a linear elastic sample has the same E_M
#                and nu_M (needs the elastic step)
#   convergence  runs it with 1.5 x the iterations (WORK/longer): the quasi-static protocol
#                has converged when E_M and nu_M no longer move (needs the elastic step)
include(${CMAKE_CURRENT_LIST_DIR}/ExampleChecks.cmake)

# The load and iterations of examples/tension/Tension.inp, for the variants.
set(force 240)
set(iterations 14000)
set(sample ${WORK}/cylinder.gdd)
# One thread: the tests run in parallel on a small machine, where OpenMP threads that wait on
# each other for a core cost far more than they save on 1000 elements.
set(run ${GRANOO} run ${INPUT} -D sample=${sample} --threads 1 --quiet)

if(STEP STREQUAL "cook")
  file(MAKE_DIRECTORY ${WORK})
  granoo_run("cooking the cylinder" ${COOKER} lattice cylinder --length 0.02 --radius 0.0025
             --count 1000 --out ${sample})
  return()
endif()

if(STEP STREQUAL "elastic")
  file(REMOVE_RECURSE ${WORK}/base)
  granoo_run("Tension.inp" ${run} -D out=${WORK}/base)
  set(results ${WORK}/base/results.json)
  granoo_json_number(${results} young_modulus e)
  granoo_json_number(${results} poisson_ratio nu)
  granoo_json_number(${results} force f)
  granoo_json_number(${results} iterations n)
  granoo_json_number(${results} broken_bonds broken)
  granoo_check_between("E_M [Pa]" ${e} 0 1e15)
  granoo_check_between("nu_M" ${nu} 0 0.5)
  granoo_check_close("load F [N]" ${f} ${force} 1e-8)
  if(NOT n EQUAL iterations OR NOT broken EQUAL 0)
    granoo_fail("${n} iterations (expected ${iterations}), ${broken} broken bonds (expected 0)")
  endif()

  # Static equilibrium at the end of the run (last row of Sensors.txt, iteration 13900).
  set(sensors ${WORK}/base/Sensors.txt)
  granoo_sensor_last(${sensors} "Support_ForceX[N]" support)
  granoo_check_close("support reaction [N]" ${support} ${force} 1e-3)
  # The ElasticProperties sensor (E_M, nu_M so far) has settled on the post-processing result:
  # the last row is 100 iterations before the end of a converged run.
  granoo_sensor_last(${sensors} "Tension_YoungModulus[Pa]" sensorE)
  granoo_sensor_last(${sensors} "Tension_PoissonRatio[-]" sensorNu)
  granoo_check_close("E_M sensor vs results.json" ${sensorE} ${e} 1e-3)
  granoo_check_close("nu_M sensor vs results.json" ${sensorNu} ${nu} 1e-3)
  granoo_sensor_last(${sensors} "xMax_DisplacementX[m]" d)
  granoo_sensor_last(${sensors} "Energy_Tension[J]" tension)
  granoo_sensor_last(${sensors} "Energy_Bending[J]" bending)
  granoo_sensor_last(${sensors} "Energy_Torsion[J]" torsion)
  # U = tension + bending + torsion and F d / 2, both in nJ; the sums and products need
  # arithmetic, so they are done on integers of 1e-15 J (the energies are ~1e-4 J).
  _granoo_parse(${tension} T)
  _granoo_parse(${bending} B)
  _granoo_parse(${torsion} R)
  _granoo_parse(${d} D)
  _granoo_scaled(T 15 t)
  _granoo_scaled(B 15 b)
  _granoo_scaled(R 15 r)
  _granoo_scaled(D 15 dd) # d in fm (1e-15 m), ~2e9
  math(EXPR strain "${t} + ${b} + ${r}")
  math(EXPR work "${force} * ${dd} / 2")
  granoo_check_close("strain energy U vs F d / 2 [fJ]" ${strain} ${work} 1e-3)
  return()
endif()

# Variants, compared with the elastic step's results.
set(base ${WORK}/base/results.json)
granoo_json_number(${base} young_modulus e0)
granoo_json_number(${base} poisson_ratio nu0)
if(STEP STREQUAL "linearity")
  math(EXPR half "${force} / 2")
  file(REMOVE_RECURSE ${WORK}/half)
  granoo_run("Tension.inp at F/2" ${run} -D out=${WORK}/half -D force=${half})
  granoo_json_number(${WORK}/half/results.json young_modulus e)
  granoo_json_number(${WORK}/half/results.json poisson_ratio nu)
  granoo_check_close("E_M at F/2 vs at F" ${e} ${e0} 5e-3)
  granoo_check_close("nu_M at F/2 vs at F" ${nu} ${nu0} 5e-3)
elseif(STEP STREQUAL "convergence")
  math(EXPR longer "${iterations} * 3 / 2")
  file(REMOVE_RECURSE ${WORK}/longer)
  granoo_run("Tension.inp with 1.5 x TotIteration" ${run} -D out=${WORK}/longer
             -D iterations=${longer})
  granoo_json_number(${WORK}/longer/results.json young_modulus e)
  granoo_json_number(${WORK}/longer/results.json poisson_ratio nu)
  granoo_check_close("E_M after ${longer} vs ${iterations} iterations" ${e} ${e0} 1e-3)
  granoo_check_close("nu_M after ${longer} vs ${iterations} iterations" ${nu} ${nu0} 1e-3)
else()
  granoo_fail("unknown STEP '${STEP}'")
endif()
