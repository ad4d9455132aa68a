cmake_minimum_required(VERSION 3.20)
project(GranOO VERSION 0.1.0
        DESCRIPTION "Discrete Element Method suite for brittle materials"
        LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GranOOOptions)
include(GranOODependencies)
include(GranOOTargets)

add_subdirectory(libUtil)
add_subdirectory(libGeometrical)
add_subdirectory(libDEM)
add_subdirectory(plugins)
add_subdirectory(apps)

if(GRANOO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(GRANOO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(GranOOPackage)
