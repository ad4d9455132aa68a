#include "GranOO/DEM/EquivalentCylinder.hpp"

#include "GranOO/Util/Error.hpp"

#include <cmath>

namespace DEM {

namespace {

const Vec3Array& Positions(const DiscreteDomain& domain, bool useInitial) {
  return useInitial ? domain.Elements().initialPosition : domain.Elements().position;
}

void RequireNotEmpty(const ElementSet& set, const char* role) {
  if (set.Empty())
    throw Util::Error(std::string("the equivalent cylinder needs a non-empty ") + role +
                          " set, and '" + set.GetId() + "' is empty",
                      {}, "check the face sets of the sample (granoo info FILE.gdd lists them)");
}

double MeanX(const Vec3Array& p, const ElementSet& set) {
  double sum = 0.;
  for (std::uint32_t i : set) sum += p.x[i];
  return sum / static_cast<double>(set.Size());
}

} // namespace

EquivalentCylinder EquivalentCylinder::Compute(const DiscreteDomain& domain,
                                               const std::string& minSet,
                                               const std::string& maxSet,
                                               const std::string& radiusSet, bool useInitial) {
  return Compute(domain, domain.GetElementSet(minSet), domain.GetElementSet(maxSet),
                 domain.GetElementSet(radiusSet), useInitial);
}

EquivalentCylinder EquivalentCylinder::Compute(const DiscreteDomain& domain,
                                               const ElementSet& minSet,
                                               const ElementSet& maxSet,
                                               const ElementSet& radiusSet, bool useInitial) {
  RequireNotEmpty(minSet, "xMin");
  RequireNotEmpty(maxSet, "xMax");
  RequireNotEmpty(radiusSet, "radius");
  const Vec3Array& p = Positions(domain, useInitial);
  const std::vector<double>& radii = domain.Elements().radius;
  const std::size_t n = radii.size();

  // Mean element radius and cross-section centroid of the whole domain.
  double radiusSum = 0., ySum = 0., zSum = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    radiusSum += radii[i];
    ySum += p.y[i];
    zSum += p.z[i];
  }
  const double count = static_cast<double>(n);
  const double meanRadius = radiusSum / count;
  const double yc = ySum / count, zc = zSum / count;

  double lateral = 0.;
  for (std::uint32_t i : radiusSet) lateral += std::hypot(p.y[i] - yc, p.z[i] - zc);

  EquivalentCylinder c;
  const double xMin = MeanX(p, minSet);
  // Eq 3.8 as corrected (GAP-9: docs/decisions.md, Sample construction) and eq 3.9.
  c.length = MeanX(p, maxSet) - xMin + 2. * meanRadius;                     // thesis eq 3.8
  c.radius = lateral / static_cast<double>(radiusSet.Size()) + meanRadius; // thesis eq 3.9
  c.axisOrigin = Eigen::Vector3d(xMin - meanRadius, yc, zc);
  c.volume = M_PI * c.radius * c.radius * c.length;
  return c;
}

} // namespace DEM
