include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# granoo_add_library(<name> <ExportName> SOURCES ... DEPENDS ...)
# A library folder holds include/GranOO/<ExportName>/ and src/; the target is GranOO::<ExportName>.
function(granoo_add_library name export_name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(${name} SHARED ${ARG_SOURCES})
  add_library(GranOO::${export_name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES
    EXPORT_NAME ${export_name}
    OUTPUT_NAME GranOO${export_name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${name} PUBLIC cxx_std_17)
  # The optimisation flags are public: -march changes Eigen's alignment of fixed-size types
  # (its ABI), so whatever includes our headers must be compiled with the same target.
  target_compile_options(${name} PRIVATE ${GRANOO_WARNING_FLAGS} PUBLIC ${GRANOO_OPT_FLAGS})
  if(GRANOO_CONTRACTS)
    target_compile_definitions(${name} PUBLIC GRANOO_CONTRACTS=1)
  endif()
  # A sanitized library needs its runtime first in whatever links it (an outside project too).
  if(GRANOO_SANITIZE)
    target_link_options(${name} INTERFACE -fsanitize=${GRANOO_SANITIZE})
  endif()
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  install(TARGETS ${name} EXPORT GranOOTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# granoo_add_executable(<name> SOURCES ... DEPENDS ...): an installed application.
function(granoo_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_compile_options(${name} PRIVATE ${GRANOO_WARNING_FLAGS} ${GRANOO_OPT_FLAGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
