# libGeometrical tests (thesis §2.4.1, Appendix A).
set(_granoo_geometrical_tests
  test_Vector
  test_Frame
  test_Quaternion
  test_Matrix
  test_Shapes
  test_Intersection
  test_Contracts)

foreach(_test IN LISTS _granoo_geometrical_tests)
  if(_test STREQUAL "test_Contracts" AND NOT GRANOO_CONTRACTS)
    granoo_add_test(${_test} SOURCES ${_test}.cpp DEPENDS)
  else()
    granoo_add_test(${_test} SOURCES ${_test}.cpp DEPENDS GranOO::Geometrical)
  endif()
endforeach()

# The contract tests run in every build type (CI builds Release): when the library itself is
# built without checks, test_Contracts links a contracts-on copy of it compiled from the same
# sources, so the checks it exercises are the library's real ones.
if(NOT GRANOO_CONTRACTS)
  get_target_property(_geometrical_sources granoo_geometrical SOURCES)
  get_target_property(_geometrical_dir granoo_geometrical SOURCE_DIR)
  list(TRANSFORM _geometrical_sources PREPEND "${_geometrical_dir}/")
  add_library(granoo_geometrical_contracts STATIC ${_geometrical_sources})
  target_include_directories(granoo_geometrical_contracts PUBLIC ${_geometrical_dir}/include)
  target_compile_definitions(granoo_geometrical_contracts PUBLIC GRANOO_CONTRACTS=1)
  target_compile_options(granoo_geometrical_contracts PRIVATE ${GRANOO_OPT_FLAGS})
  target_link_libraries(granoo_geometrical_contracts PUBLIC GranOO::Util Eigen3::Eigen)
  target_link_libraries(test_Contracts PRIVATE granoo_geometrical_contracts)
endif()
