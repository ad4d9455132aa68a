#pragma once

#include "GranOO/Geometrical/Box.hpp"
#include "GranOO/Geometrical/Cylinder.hpp"
#include "GranOO/Geometrical/Plane.hpp"
#include "GranOO/Geometrical/Shape.hpp"
#include "GranOO/Geometrical/Sphere.hpp"

namespace Geom {

// Intersection tests between shapes (thesis §2.4.1: a volume tests its intersection with another).
// All shapes are closed sets: TOUCHING COUNTS AS INTERSECTING (a distance exactly equal to the sum
// of the radii, a shared face, edge or vertex). The sphere tests compare squared distances, so
// exact tangency with exactly representable data is reported as intersecting. BoxBox is
// conservative by a rounding margin: boxes within about 1e-15 (relative to their size and
// distance) of touching are reported as intersecting.
class Intersection {
public:
  // ||c1 - c2|| <= r1 + r2.
  static bool SphereSphere(const Sphere& a, const Sphere& b);
  // Oriented box: distance from the centre to the closest point of the solid box <= r.
  static bool SphereBox(const Sphere& s, const Box& b);
  // The sphere cuts or touches the infinite plane: |signed distance| <= r.
  static bool SpherePlane(const Sphere& s, const Plane& p);
  // Finite oriented cylinder: distance from the centre to the closest point of the solid
  // cylinder (caps included) <= r.
  static bool SphereCylinder(const Sphere& s, const Cylinder& c);
  // Oriented boxes: separating-axis theorem on the 15 candidate axes (3 + 3 face normals, 9 edge
  // cross products). Cross products of (nearly) parallel edges are degenerate; the rounding
  // margin makes them never separate, which is correct since the face normals then suffice.
  static bool BoxBox(const Box& a, const Box& b);

  // Dispatch on the dynamic types, in either order. Throws Util::Error for a pair without a
  // test.
  static bool Intersects(const Shape& a, const Shape& b);
};

} // namespace Geom
