granoo_add_executable(granoo-bench
  SOURCES main.cpp
  DEPENDS GranOO::DEM GranOO::Plugins)
target_link_options(granoo-bench PRIVATE "LINKER:--no-as-needed")
