# Build type, compiler flags and user options.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(GRANOO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRANOO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GRANOO_MPI "Share campaigns among MPI ranks when Open MPI is installed (docs/scaling.md)"
       ON)
option(GRANOO_NATIVE "Optimise for the building machine (-march=native)" ON)

# Contract checks (preconditions, frame consistency, index bounds): on in Debug, off otherwise.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(_granoo_contracts_default ON)
else()
  set(_granoo_contracts_default OFF)
endif()
option(GRANOO_CONTRACTS "Enable contract checks" ${_granoo_contracts_default})

# Release is -O3 in CMake; -fno-math-errno lets sqrt vectorise.
set(GRANOO_OPT_FLAGS -fno-math-errno)
if(GRANOO_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native GRANOO_HAS_MARCH_NATIVE)
  if(GRANOO_HAS_MARCH_NATIVE)
    list(APPEND GRANOO_OPT_FLAGS -march=native)
  endif()
endif()
set(GRANOO_WARNING_FLAGS -Wall -Wextra -Wpedantic)

# Sanitizers for the whole build, e.g. -DGRANOO_SANITIZE=address,undefined (scripts/test.sh runs
# the suite so after the Release one): every object and link, frame pointers kept for the
# reports, undefined behaviour fatal so that a test fails on it.
set(GRANOO_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
if(GRANOO_SANITIZE)
  add_compile_options(-fsanitize=${GRANOO_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${GRANOO_SANITIZE})
endif()

# libFuzzer targets of the parsers (tests/fuzz), clang only: every object is instrumented for
# the fuzzer's coverage; CTest runs each target GRANOO_FUZZ_SECONDS (scripts/test-fuzz.sh turns
# it on, with the sanitizers, when clang is installed).
option(GRANOO_FUZZ "Build the libFuzzer targets of the parsers (needs clang)" OFF)
set(GRANOO_FUZZ_SECONDS 60 CACHE STRING "Seconds of each fuzz target's CTest run")
if(GRANOO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRANOO_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
