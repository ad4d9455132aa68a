// Rotates the x axis by a quarter turn about z and checks it lands on y: proves the headers and
// the shared libraries of an installed GranOO are usable from outside the source tree.
#include "GranOO/Geometrical/Quaternion.hpp"
#include "GranOO/Geometrical/Vector.hpp"
#include "GranOO/Util/Error.hpp"

#include <cmath>
#include <cstdio>

int main() {
  const Geom::Quaternion q(Geom::Vector(0., 0., 1.), M_PI / 2.);
  const Geom::Vector v = q.Rotate(Geom::Vector(1., 0., 0.));
  const double error = std::abs(v.X()) + std::abs(v.Y() - 1.) + std::abs(v.Z());
  const Util::Error e("consumer check", {"consumer.inp", 3, "Load", "Id"});
  std::printf("rotated x axis: (%g, %g, %g); error message: %s\n", v.X(), v.Y(), v.Z(), e.what());
  return error < 1e-14 ? 0 : 1;
}
