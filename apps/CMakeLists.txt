# granoo: the command-line application (run, info, dump, plugins).
granoo_add_executable(granoo
  SOURCES
    granoo/main.cpp
    granoo/Dump.cpp
    granoo/Info.cpp
    granoo/Output.cpp
    granoo/Plugins.cpp
  DEPENDS
    GranOO::DEM GranOO::Plugins)
target_compile_definitions(granoo PRIVATE GRANOO_VERSION="${PROJECT_VERSION}")
# The standard plugins register themselves from static initialisers and granoo references no
# symbol of their library: keep it linked even where the linker defaults to --as-needed.
target_link_options(granoo PRIVATE "LINKER:--no-as-needed")
add_subdirectory(cooker)
add_subdirectory(calibrate)
add_subdirectory(bench)
