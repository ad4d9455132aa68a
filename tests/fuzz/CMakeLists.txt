# libFuzzer targets of the parsers (GRANOO_FUZZ=ON, clang; cmake/GranOOOptions.cmake): the .inp
# reader, the .gdd loader (plain and gzip) and the command lines. Each is run by CTest for
# GRANOO_FUZZ_SECONDS from its seed corpus (label fuzz; scripts/test-fuzz.sh builds and runs
# them); scripts/fuzz.sh runs them for an hour.
# A crash, a sanitizer report, a leak or a hang fails the test and leaves the input as
# fuzz-<target>/crash-* (or leak-*, timeout-*) in this build folder: fix it, and keep the input
# in regressions/<target>/, which CTest replays (fuzz.<target>.regressions).

# granoo_add_fuzzer(<name> SOURCES ... DEPENDS ... SEEDS <files or folders>...)
function(granoo_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;SEEDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-${name})
  file(MAKE_DIRECTORY ${_work}/corpus ${_work}/seeds)
  foreach(_seed IN LISTS ARG_SEEDS)
    file(COPY ${_seed} DESTINATION ${_work}/seeds)
  endforeach()
  add_test(NAME fuzz.${name}
           COMMAND ${name} -max_total_time=${GRANOO_FUZZ_SECONDS} -timeout=20
                   -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${_work}/
                   ${_work}/corpus ${_work}/seeds
           WORKING_DIRECTORY ${_work})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
                       TIMEOUT ${GRANOO_FUZZ_SECONDS}0)
  # The inputs that once crashed it (regressions/<name>/), each run once.
  file(GLOB _found ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(_found)
    add_test(NAME fuzz.${name}.regressions COMMAND ${name} ${_found}
             WORKING_DIRECTORY ${_work})
    set_tests_properties(fuzz.${name}.regressions PROPERTIES LABELS fuzz)
  endif()
endfunction()

file(GLOB _granoo_input_seeds ${PROJECT_SOURCE_DIR}/examples/*/*.inp
     ${PROJECT_SOURCE_DIR}/tests/dem/data/inputs/*.inp)
granoo_add_fuzzer(fuzz_input SOURCES fuzz_input.cpp DEPENDS GranOO::Plugins
                  SEEDS ${_granoo_input_seeds})

# The committed samples as they are, and the text one prefixed with 'Z' (compressed by the
# target).
set(_granoo_sample_seeds ${PROJECT_SOURCE_DIR}/tests/dem/data/chain_v1.gdd)
file(READ ${PROJECT_SOURCE_DIR}/tests/dem/data/chain_v1.gdd _granoo_chain)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/chain_v1_gzip "Z${_granoo_chain}")
list(APPEND _granoo_sample_seeds ${CMAKE_CURRENT_BINARY_DIR}/chain_v1_gzip
     ${PROJECT_SOURCE_DIR}/tests/dem/data/chain_v7_binary.gdd)
granoo_add_fuzzer(fuzz_sample SOURCES fuzz_sample.cpp DEPENDS GranOO::Plugins
                  SEEDS ${_granoo_sample_seeds})

granoo_add_fuzzer(fuzz_command_line
  SOURCES fuzz_command_line.cpp ${PROJECT_SOURCE_DIR}/apps/calibrate/CalibrateArguments.cpp
  DEPENDS GranOO::Run granoo_cooker_core
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/command_line)
target_include_directories(fuzz_command_line PRIVATE ${PROJECT_SOURCE_DIR}/apps/calibrate)
