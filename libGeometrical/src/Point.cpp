#include "GranOO/Geometrical/Point.hpp"

#include <ostream>

namespace Geom {

std::ostream& operator<<(std::ostream& out, const Point& p) {
  return out << '(' << p.X() << ", " << p.Y() << ", " << p.Z() << ')';
}

} // namespace Geom
