# granoo-calibrate: micro parameters from target macroscopic properties (thesis §3.4–3.6).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_calibration.py GRANOO_PLOT_SCRIPT)
configure_file(PlotScript.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/PlotScript.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS plot_calibration.py)
granoo_add_executable(granoo-calibrate
  SOURCES main.cpp CalibrateArguments.cpp Calibration.cpp CalibrationReport.cpp SampleTests.cpp
  DEPENDS GranOO::DEM granoo_cluster $<$<BOOL:${OpenMP_CXX_FOUND}>:OpenMP::OpenMP_CXX>)
target_include_directories(granoo-calibrate PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
