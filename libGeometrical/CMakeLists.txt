granoo_add_library(granoo_geometrical Geometrical
  SOURCES
  PUBLIC_DEPENDS
    GranOO::Util Eigen3::Eigen)
