# Third-party packages, all from Debian (see scripts/install-deps.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(Boost 1.71 REQUIRED COMPONENTS serialization iostreams)
# The CRC-32 of binary .gdd files.
find_package(ZLIB REQUIRED)
find_package(OpenMP COMPONENTS CXX)
find_package(Threads REQUIRED)
# Optional: granoo-calibrate and granoo-lapping campaign share their runs among the ranks of
# an mpirun launch (apps/cluster); without MPI they run on one machine.
if(GRANOO_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
# The SaveHDF5 plugin (serial HDF5, C API; a private dependency of the plugins library).
enable_language(C) # FindHDF5 probes its C component with a C compiler
find_package(HDF5 REQUIRED COMPONENTS C)
# granoo render writes PNG pictures.
find_package(PNG REQUIRED)
if(GRANOO_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(GRANOO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
