# The ranks of an mpirun launch, among which granoo-calibrate and granoo-lapping campaign share
# their independent runs (docs/scaling.md). Without MPI (not installed, or GRANOO_MPI off) the
# same code is one rank of one.
add_library(granoo_cluster STATIC src/Ranks.cpp)
target_include_directories(granoo_cluster PUBLIC include)
target_compile_features(granoo_cluster PUBLIC cxx_std_17)
target_compile_options(granoo_cluster PRIVATE ${GRANOO_WARNING_FLAGS} ${GRANOO_OPT_FLAGS})
target_link_libraries(granoo_cluster PUBLIC GranOO::Util)
if(MPI_CXX_FOUND)
  target_compile_definitions(granoo_cluster PRIVATE GRANOO_HAVE_MPI=1)
  target_link_libraries(granoo_cluster PRIVATE MPI::MPI_CXX)
endif()
