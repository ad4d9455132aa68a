#include "GranOO/Geometrical/Vector.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace Geom {

Vector Vector::GetOrthogonalVector() const {
  const Eigen::Vector3d a = v_.cwiseAbs();
  const double scale = a.maxCoeff();
  if (!(scale > 0.)) return Vector(1., 0., 0., *frame_);
  // Scaled copy: its largest component is ±1, so the cross product below has a norm >= 1 and
  // neither underflows nor overflows.
  const Eigen::Vector3d w = v_ / scale;
  Eigen::Vector3d n;
  if (a.x() <= a.y() && a.x() <= a.z()) {
    n = Eigen::Vector3d(0., w.z(), -w.y()); // w ∧ x̂
  } else if (a.y() <= a.z()) {
    n = Eigen::Vector3d(-w.z(), 0., w.x()); // w ∧ ŷ
  } else {
    n = Eigen::Vector3d(w.y(), -w.x(), 0.); // w ∧ ẑ
  }
  return Vector(n / n.norm(), *frame_);
}

std::ostream& operator<<(std::ostream& out, const Vector& v) {
  return out << '(' << v.X() << ", " << v.Y() << ", " << v.Z() << ')';
}

} // namespace Geom
