# Google Benchmark programs (find_package(benchmark) is done in cmake/GranOODependencies.cmake).

# libGeometrical against raw Eigen, the operations of the thesis's Fig 2.9 (thesis §2.4.1).
add_executable(bench_geometry bench_geometry.cpp)
target_compile_options(bench_geometry PRIVATE ${GRANOO_WARNING_FLAGS} ${GRANOO_OPT_FLAGS})
target_link_libraries(bench_geometry PRIVATE GranOO::Geometrical benchmark::benchmark)

# The contact detection and laws of libDEM on a random cloud (ns per particle-step).
add_executable(bench_contacts bench_contacts.cpp)
target_compile_options(bench_contacts PRIVATE ${GRANOO_WARNING_FLAGS} ${GRANOO_OPT_FLAGS})
target_link_libraries(bench_contacts PRIVATE GranOO::DEM benchmark::benchmark)
