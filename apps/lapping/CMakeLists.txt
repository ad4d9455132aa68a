# granoo-lapping: the lapping experiment of thesis ch.4 (block, run, campaign). The scene's
# input (examples/lapping/Lapping.inp), the default micro parameters
# (examples/micro-parameters.json) and the plot script are compiled in.
file(READ ${PROJECT_SOURCE_DIR}/examples/lapping/Lapping.inp GRANOO_LAPPING_INP)
file(READ ${PROJECT_SOURCE_DIR}/examples/micro-parameters.json GRANOO_MICRO_JSON)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_lapping.py GRANOO_LAPPING_PLOT)
configure_file(PlotLapping.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/PlotLapping.hpp @ONLY)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/campaign_lapping.py GRANOO_CAMPAIGN_SCRIPT)
configure_file(CampaignScript.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/CampaignScript.hpp @ONLY)
configure_file(LappingInput.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/LappingInput.hpp @ONLY)
configure_file(DefaultMicroParameters.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/DefaultMicroParameters.hpp
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/examples/lapping/Lapping.inp
             ${PROJECT_SOURCE_DIR}/examples/micro-parameters.json
             ${CMAKE_CURRENT_SOURCE_DIR}/plot_lapping.py
             ${CMAKE_CURRENT_SOURCE_DIR}/campaign_lapping.py)
granoo_add_executable(granoo-lapping
  SOURCES main.cpp ColumnTable.cpp LappingAnalysis.cpp LappingBlock.cpp LappingCampaign.cpp LappingReport.cpp
          LappingRun.cpp LappingScene.cpp MicroParameters.cpp
  DEPENDS granoo_cooker_core granoo_cluster GranOO::Plugins)
target_include_directories(granoo-lapping PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_options(granoo-lapping PRIVATE "LINKER:--no-as-needed")
