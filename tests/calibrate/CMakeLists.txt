# granoo-calibrate and SolveStatic end to end (run_calibration_test.py): calibrate back known
# micro parameters on a 1500-element cylinder, their validity on two other seeds, and the
# static solution against dynamic relaxation on a small sample, the calibrated gauge section
# against the dynamic tension test.
if(NOT TARGET granoo OR NOT TARGET cooker OR NOT TARGET granoo-calibrate)
  return()
endif()
set(_driver ${CMAKE_CURRENT_SOURCE_DIR}/run_calibration_test.py)
set(_args --granoo $<TARGET_FILE:granoo> --cooker $<TARGET_FILE:cooker>
          --calibrate $<TARGET_FILE:granoo-calibrate> --examples ${PROJECT_SOURCE_DIR}/examples
          --work ${CMAKE_CURRENT_BINARY_DIR}/work)
foreach(_step roundtrip validation static_vs_dynamic unreachable missed dynamic_gauge)
  add_test(NAME calibrate.${_step} COMMAND /usr/bin/python3 ${_driver} ${_step} ${_args})
endforeach()
set_tests_properties(calibrate.roundtrip PROPERTIES FIXTURES_SETUP calibrate_roundtrip)
set_tests_properties(calibrate.validation calibrate.unreachable calibrate.missed
                     calibrate.dynamic_gauge
                     PROPERTIES FIXTURES_REQUIRED calibrate_roundtrip)
# The longest runs: the sanitizer stage skips them (scripts/test-sanitizers.sh), whose code
# paths it runs in roundtrip and dynamic_gauge.
set_tests_properties(calibrate.validation calibrate.missed PROPERTIES LABELS slow)
