# The standard plugins (thesis §2.7, Appendix B): one plugin per src/<PluginName>.cpp, registered
# there with GRANOO_REGISTER_PLUGIN together with its attributes.
# A plugin is one file: the build compiles every src/*.cpp and lists the names they register
# (StandardPlugInNames), so adding a plugin edits no list.
file(GLOB _granoo_plugin_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB _granoo_law_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/libDEM/src/*.cpp)
# Editing a registration reconfigures, so that the list follows.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${_granoo_plugin_sources} ${_granoo_law_sources})
set(_granoo_names "")
foreach(_source IN LISTS _granoo_plugin_sources _granoo_law_sources)
  file(STRINGS ${_source} _lines
       REGEX "GRANOO_REGISTER_(PLUGIN|BOND_LAW)\\([A-Za-z0-9_]+, \"[A-Za-z0-9_]+\"")
  foreach(_line IN LISTS _lines)
    string(REGEX REPLACE ".*GRANOO_REGISTER_([A-Z_]+)\\([A-Za-z0-9_]+, \"([A-Za-z0-9_]+)\".*"
           "\\1;\\2" _found "${_line}")
    list(GET _found 0 _kind)
    list(GET _found 1 _name)
    if(_kind STREQUAL "BOND_LAW")
      set(_name "ConvertBondTo${_name}")
    endif()
    list(APPEND _granoo_names "\"${_name}\"")
  endforeach()
endforeach()
list(SORT _granoo_names)
list(JOIN _granoo_names ", " GRANOO_STANDARD_PLUGIN_NAMES)
configure_file(src/StandardPlugIns.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/StandardPlugIns.cpp @ONLY)

granoo_add_library(granoo_plugins Plugins
  SOURCES
    ${_granoo_plugin_sources}
    ${CMAKE_CURRENT_BINARY_DIR}/StandardPlugIns.cpp
  PUBLIC_DEPENDS
    GranOO::DEM
  PRIVATE_DEPENDS
    ${HDF5_C_LIBRARIES})
target_include_directories(granoo_plugins SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(granoo_plugins PRIVATE ${HDF5_C_DEFINITIONS})
