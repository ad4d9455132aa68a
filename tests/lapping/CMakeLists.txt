# granoo-lapping end to end on a reduced scene (run_lapping_test.py): the block, the whole
# pipeline of one run, its errors on bad input, a resumed two-run campaign, a run continued
# from its checkpoint, and the campaign stopped by a signal and continued.
if(NOT TARGET granoo OR NOT TARGET cooker OR NOT TARGET granoo-lapping)
  return()
endif()
set(_driver ${CMAKE_CURRENT_SOURCE_DIR}/run_lapping_test.py)
set(_args --lapping $<TARGET_FILE:granoo-lapping> --granoo $<TARGET_FILE:granoo>
          --cooker $<TARGET_FILE:cooker> --work ${CMAKE_CURRENT_BINARY_DIR}/work)
foreach(_step block scene bad_arguments campaign restart campaign_restart)
  add_test(NAME lapping.${_step} COMMAND /usr/bin/python3 ${_driver} ${_step} ${_args})
endforeach()
set_tests_properties(lapping.block PROPERTIES FIXTURES_SETUP lapping_block)
set_tests_properties(lapping.scene lapping.bad_arguments lapping.campaign lapping.restart PROPERTIES
                     FIXTURES_REQUIRED lapping_block TIMEOUT 600)
# campaign_restart compares its runs with the uninterrupted campaign's.
set_tests_properties(lapping.campaign PROPERTIES FIXTURES_SETUP lapping_campaign)
set_tests_properties(lapping.campaign_restart PROPERTIES
                     FIXTURES_REQUIRED "lapping_block;lapping_campaign" TIMEOUT 600)
# The longest run: the sanitizer stage skips it (scripts/test-sanitizers.sh); restart runs the
# same pipeline, shorter.
set_tests_properties(lapping.scene PROPERTIES LABELS slow)
