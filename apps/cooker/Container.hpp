#pragma once

#include <array>

// The walls of a compaction (reduced units, axis x). The shear wall is the plane x = xLo
// (normal +x); it moves tangentially along y (shearOffset, shearVelocity) and drags the
// elements touching it by Coulomb-limited viscous friction. The pressure wall is the plane
// x = xHi (normal -x), either held fixed or pushed by a pressure with its own mass. The lateral
// repulsive walls are the cylinder surface of radius `radius` about the x axis, or the planes
// y = yLo, yHi and z = zLo, zHi of a box. All walls are frictionless except the shear wall.
// A box may be periodic along some axes: it then has no walls across them, and its elements
// interact with the nearest images (periods xHi - xLo, ...).
struct Container {
  enum class Kind { Cylinder, Box };
  Kind kind = Kind::Cylinder;
  std::array<bool, 3> periodic = {false, false, false};
  double xLo = 0., xHi = 0.;
  double radius = 0.;
  double yLo = 0., yHi = 0., zLo = 0., zHi = 0.;

  double shearOffset = 0., shearVelocity = 0.; // along y
  bool shearFriction = false;

  // Pressure wall: free (pushed by `pressure` over `EndArea()`, mass `wallMass`) or fixed.
  bool pressureWallFree = false;
  double pressure = 0., wallMass = 1., wallVelocity = 0.;

  bool AnyPeriodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  // The period along an axis, 0 along an aperiodic one.
  double Period(int axis) const {
    const double edge[3] = {xHi - xLo, yHi - yLo, zHi - zLo};
    return periodic[axis] ? edge[axis] : 0.;
  }
  double EndArea() const {
    return kind == Kind::Cylinder ? 3.14159265358979323846 * radius * radius
                                  : (yHi - yLo) * (zHi - zLo);
  }
  double LateralArea() const {
    return kind == Kind::Cylinder ? 2. * 3.14159265358979323846 * radius * (xHi - xLo)
                                  : 2. * (xHi - xLo) * ((yHi - yLo) + (zHi - zLo));
  }
  double Volume() const { return EndArea() * (xHi - xLo); }
  // The area of the walls (a box's periodic faces are none).
  double WallArea() const {
    if (kind == Kind::Cylinder) return 2. * EndArea() + LateralArea();
    const double edge[3] = {xHi - xLo, yHi - yLo, zHi - zLo};
    double area = 0.;
    for (int a = 0; a < 3; ++a)
      if (!periodic[a]) area += 2. * edge[(a + 1) % 3] * edge[(a + 2) % 3];
    return area;
  }
};
