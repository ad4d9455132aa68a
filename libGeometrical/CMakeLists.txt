granoo_add_library(granoo_geometrical Geometrical
  SOURCES
    src/Frame.cpp
    src/Vector.cpp
    src/Point.cpp
    src/Matrix.cpp
    src/Quaternion.cpp
    src/Sphere.cpp
    src/Box.cpp
    src/Cylinder.cpp
    src/Cone.cpp
    src/Rectangle.cpp
    src/Disk.cpp
    src/Plane.cpp
    src/Intersection.cpp
  PUBLIC_DEPENDS
    GranOO::Util Eigen3::Eigen)
