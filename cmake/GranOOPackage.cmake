# Exported CMake package: an outside project does find_package(GranOO) and links GranOO::Util,
# GranOO::Geometrical, GranOO::DEM, either from the build tree or from an install prefix.
include(CMakePackageConfigHelpers)
set(GRANOO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/GranOO)

install(EXPORT GranOOTargets NAMESPACE GranOO:: DESTINATION ${GRANOO_CMAKE_DIR})
export(EXPORT GranOOTargets NAMESPACE GranOO::
       FILE ${PROJECT_BINARY_DIR}/GranOOTargets.cmake)

configure_package_config_file(cmake/GranOOConfig.cmake.in
  ${PROJECT_BINARY_DIR}/GranOOConfig.cmake
  INSTALL_DESTINATION ${GRANOO_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/GranOOConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/GranOOConfig.cmake
              ${PROJECT_BINARY_DIR}/GranOOConfigVersion.cmake
        DESTINATION ${GRANOO_CMAKE_DIR})
