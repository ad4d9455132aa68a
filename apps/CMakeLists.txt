add_subdirectory(run)
add_subdirectory(cluster)

# granoo: the command-line application (run, info, dump, convert, plugins, export, render).
granoo_add_executable(granoo
  SOURCES
    granoo/main.cpp
    granoo/Convert.cpp
    granoo/Dump.cpp
    granoo/Info.cpp
    granoo/Output.cpp
    granoo/Plugins.cpp
    granoo/Export.cpp
    granoo/PngImage.cpp
    granoo/Render.cpp
    granoo/SphereRenderer.cpp
  DEPENDS
    GranOO::DEM GranOO::Plugins GranOO::Run PNG::PNG)
target_compile_definitions(granoo PRIVATE GRANOO_VERSION="${PROJECT_VERSION}")
# The standard plugins register themselves from static initialisers and granoo references no
# symbol of their library: keep it linked even where the linker defaults to --as-needed.
target_link_options(granoo PRIVATE "LINKER:--no-as-needed")
add_subdirectory(cooker)
add_subdirectory(calibrate)
add_subdirectory(lapping)
add_subdirectory(bench)

# granoo-plot: the Python plot tool (matplotlib), installed with the applications and copied to
# build/bin next to them.
configure_file(plot/granoo-plot ${PROJECT_BINARY_DIR}/bin/granoo-plot COPYONLY)
install(PROGRAMS plot/granoo-plot DESTINATION ${CMAKE_INSTALL_BINDIR})
