#include "GranOO/DEM/TensionElasticity.hpp"

#include <cmath>
#include <limits>

namespace DEM {

TensionElasticity TensionElasticity::Measure(const TensionSpecimen& initial,
                                             const TensionSpecimen& current, double force) {
  TensionElasticity t;
  t.l0 = initial.length;
  t.r0 = 0.25 * initial.lateral.sum();
  t.dl = current.length - t.l0;
  t.dr = 0.25 * current.lateral.sum() - t.r0;
  t.youngModulus = t.poissonRatio = std::numeric_limits<double>::quiet_NaN();
  if (t.dl != 0.) {
    t.youngModulus = force / initial.area * (t.l0 / t.dl); // thesis eq 3.11
    t.poissonRatio = -(t.dr / t.r0) * (t.l0 / t.dl);       // thesis eq 3.12
  }
  return t;
}

} // namespace DEM
