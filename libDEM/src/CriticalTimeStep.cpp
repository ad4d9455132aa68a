#include "GranOO/DEM/CriticalTimeStep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace DEM {

double CriticalTimeStep::Compute(DiscreteDomain& domain) {
  const DiscreteDomain::Adjacency& adj = domain.GetAdjacency();
  const ElementArrays& e = domain.Elements();
  const BondArrays& b = domain.Bonds();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < e.Size(); ++i) {
    double kLinear = 0., kAngular = 0.;
    for (std::uint32_t k = adj.start[i]; k < adj.start[i + 1]; ++k) {
      const std::uint32_t j = adj.bond[k];
      if (b.broken[j] || b.kind[j] == BondKind::Plain) continue;
      const double length = b.restLength[j];
      // shear = 6EI/L^2, bending = 2EI/L: 12EI/L^3 = 2 shear / L, 4EI/L = 2 bending.
      kLinear += std::max(b.axial[j], 2. * b.shear[j] / length);
      kAngular += std::max(2. * b.bending[j], b.torsion[j]);
    }
    if (kLinear > 0.) best = std::min(best, std::sqrt(e.mass[i] / kLinear));
    if (kAngular > 0.) best = std::min(best, std::sqrt(e.inertia[i] / kAngular));
  }
  return best;
}

} // namespace DEM
