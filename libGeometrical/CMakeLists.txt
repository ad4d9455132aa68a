granoo_add_library(granoo_geometrical Geometrical
  SOURCES
    src/Frame.cpp
  PUBLIC_DEPENDS
    GranOO::Util Eigen3::Eigen)
