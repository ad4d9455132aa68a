# `granoo run`'s command line as a library, so that a user's own executable (the thesis's
# Main.cpp, examples/custom-plugin) is the same program as `granoo run`: GranOO::Run.
granoo_add_library(granoo_run Run
  SOURCES src/RunCommand.cpp
  PUBLIC_DEPENDS GranOO::DEM)
