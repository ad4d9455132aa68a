granoo_add_executable(cooker
  SOURCES main.cpp LatticeCooker.cpp
  DEPENDS GranOO::DEM)
