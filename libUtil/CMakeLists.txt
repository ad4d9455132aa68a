granoo_add_library(granoo_util Util
  SOURCES
    src/Contract.cpp
    src/Error.cpp
  PUBLIC_DEPENDS
    tinyxml2::tinyxml2)
