#include "GranOO/DEM/TensionElasticity.hpp"

#include <cmath>
#include <limits>

namespace DEM {

TensionElasticity TensionElasticity::Measure(const EquivalentCylinder& initial,
                                             const EquivalentCylinder& current, double force) {
  TensionElasticity t;
  t.l0 = initial.length;
  t.r0 = initial.radius;
  t.dl = current.length - t.l0;
  t.dr = current.radius - t.r0;
  t.youngModulus = t.poissonRatio = std::numeric_limits<double>::quiet_NaN();
  if (t.dl != 0.) {
    t.youngModulus = force / (M_PI * t.r0 * t.r0) * (t.l0 / t.dl); // thesis eq 3.11
    t.poissonRatio = -(t.dr / t.r0) * (t.l0 / t.dl);              // thesis eq 3.12
  }
  return t;
}

} // namespace DEM
