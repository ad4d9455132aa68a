# The sample builders (compaction engine, protocols, bonding) as a static library shared by the
# cooker and its tests (tests/cooker).
add_library(granoo_cooker_core STATIC
  CompactionCooker.cpp
  CompactionEngine.cpp
  CompactionParameters.cpp
  CookerArguments.cpp
  DetectionBenchmark.cpp
  DynamicCompaction.cpp
  GridPlacement.cpp
  GrowthCompaction.cpp
  LatticeCooker.cpp
  NeighbourList.cpp
  SampleBuilder.cpp
  SampleCutter.cpp
  PressureFit.cpp
  TargetFit.cpp)
target_include_directories(granoo_cooker_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(granoo_cooker_core PRIVATE ${GRANOO_WARNING_FLAGS} ${GRANOO_OPT_FLAGS})
target_link_libraries(granoo_cooker_core PUBLIC GranOO::DEM)

granoo_add_executable(cooker
  SOURCES main.cpp
  DEPENDS granoo_cooker_core)
