# A user project on top of GranOO (thesis §2.6.3): an executable made of the thesis's Main.cpp,
# one user plugin and one user bond law, linked with GranOO's libraries and its standard
# plugins. Configure it against a GranOO build tree or install prefix:
#   cmake -S . -B build -DGranOO_DIR=/path/to/granoo/build            (build tree)
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/granoo/prefix    (install tree)
#   cmake --build build
cmake_minimum_required(VERSION 3.20)
project(MyGranOO LANGUAGES CXX)

find_package(GranOO REQUIRED)

add_executable(my-granoo
  main.cpp
  ApplyGravity.cpp     # a user plugin
  HardeningSpring.cpp) # a user bond law; add yours here, one .cpp each
target_link_libraries(my-granoo PRIVATE GranOO::Run GranOO::Plugins)
# The standard plugins register themselves from static initialisers and main.cpp uses no symbol
# of their library: keep it linked where the linker defaults to --as-needed (Ubuntu, ...).
target_link_options(my-granoo PRIVATE "LINKER:--no-as-needed")
