# libUtil tests. Their data live in tests/util/data, passed as GRANOO_UTIL_TEST_DATA_DIR.
set(_granoo_util_tests
  test_StringDistance
  test_XmlDocument
  test_Factory
  test_Logger
  test_ProgressBar
  test_MathFunction
  test_Statistics
  test_CommandLine
  test_ResourceLimits
  test_StopSignals)

foreach(_test IN LISTS _granoo_util_tests)
  granoo_add_test(${_test} SOURCES ${_test}.cpp DEPENDS GranOO::Util)
  target_compile_definitions(${_test} PRIVATE
    GRANOO_UTIL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()
