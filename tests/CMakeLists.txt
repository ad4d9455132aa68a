include(GoogleTest)

# granoo_add_test(<name> SOURCES ... DEPENDS ...): one GoogleTest executable, its tests run by CTest.
function(granoo_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${GRANOO_WARNING_FLAGS} ${GRANOO_OPT_FLAGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GRANOO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

add_subdirectory(util)
add_subdirectory(geometrical)
add_subdirectory(dem)
add_subdirectory(package)
add_subdirectory(cooker)
add_subdirectory(examples)
add_subdirectory(output)
add_subdirectory(docs)
add_subdirectory(calibrate)
add_subdirectory(lapping)
add_subdirectory(cluster)
if(GRANOO_FUZZ)
  add_subdirectory(fuzz)
endif()
