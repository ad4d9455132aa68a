# libGeometrical tests (SPEC §2.4, §3.3).
set(_granoo_geometrical_tests
  test_Vector
  test_Frame
  test_Quaternion
  test_Matrix
  test_Shapes
  test_Intersection
  test_Contracts)

foreach(_test IN LISTS _granoo_geometrical_tests)
  granoo_add_test(${_test} SOURCES ${_test}.cpp DEPENDS GranOO::Geometrical)
endforeach()
