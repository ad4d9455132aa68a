#include "GranOO/DEM/ExternalSurface.hpp"

#include "GranOO/Util/Error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace DEM {

namespace {

// One axis of the grid: nodes lower + k step, k in [0, count); periodic: wrapping around.
struct GridAxis {
  Eigen::Vector3d unit;
  int coordinate = -1; // the coordinate axis it is along (periodic domains), else -1
  bool periodic = false;
  double lower = 0., step = 1., period = 0.;
  long count = 1;

  double Coordinate(const Eigen::Vector3d& p, const PeriodicBox& box) const {
    return ProjectedCoordinate(p, unit, coordinate, box);
  }
  // Along a coordinate axis (periodic domains) the wrapped coordinate, else the projection.
  static double ProjectedCoordinate(const Eigen::Vector3d& p, const Eigen::Vector3d& unit,
                                    int coordinate, const PeriodicBox& box) {
    return coordinate >= 0 ? box.Wrapped(p)[coordinate] : p.dot(unit);
  }
  // The signed offset from node k to s (the nearest image along a periodic axis).
  double Offset(double s, long k) const {
    const double d = s - (lower + static_cast<double>(k) * step);
    return periodic ? d - period * std::nearbyint(d / period) : d;
  }
};

GridAxis MakeAxis(const Eigen::Vector3d& unit, int coordinate, const PeriodicBox& box,
                  double spacing, double lo, double hi) {
  GridAxis a;
  a.unit = unit;
  a.coordinate = coordinate;
  a.periodic = coordinate >= 0 && box.periodic[coordinate];
  if (a.periodic) {
    a.lower = box.lower[coordinate];
    a.period = box.length[coordinate];
    a.count = std::max(1L, std::lround(a.period / spacing));
    a.step = a.period / static_cast<double>(a.count);
  } else {
    a.lower = lo;
    a.step = spacing;
    a.count = static_cast<long>(std::floor((hi - lo) / spacing)) + 1;
  }
  return a;
}

} // namespace

std::vector<std::uint32_t> ExternalSurface::Find(const DiscreteDomain& domain,
                                                 const std::vector<std::uint32_t>& members,
                                                 const Eigen::Vector3d& direction,
                                                 double spacing) {
  if (!direction.allFinite() || !(direction.norm() > 0.))
    throw Util::Error("surface detection: the direction must be a finite non-zero vector");
  if (!(spacing > 0.) || !std::isfinite(spacing))
    throw Util::Error("surface detection: the grid spacing must be positive and finite");
  const ElementArrays& e = domain.Elements();
  const PeriodicBox& box = e.periodicity;
  const Eigen::Vector3d v0 = direction.normalized();
  Eigen::Vector3d v1 = v0.unitOrthogonal(), v2 = v0.cross(v1);
  int c1 = -1, c2 = -1;
  if (box.Any()) {
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (std::abs(std::abs(v0[a]) - 1.) < 1e-12) axis = a;
    if (axis < 0 || box.periodic[axis])
      throw Util::Error("surface detection in a periodic domain: the direction must be a "
                        "coordinate axis that is not periodic",
                        {}, "for the lapping block, periodic along X and Z: DirectionY=\"-1\"");
    c1 = (axis + 1) % 3, c2 = (axis + 2) % 3;
    v1 = Eigen::Vector3d::Unit(c1), v2 = Eigen::Vector3d::Unit(c2);
  }
  std::vector<std::uint32_t> spheres;
  for (const std::uint32_t i : members)
    if (!e.IsPlane(i)) spheres.push_back(i);
  if (spheres.empty()) return {};
  const double inf = std::numeric_limits<double>::infinity();
  double lo1 = inf, hi1 = -inf, lo2 = inf, hi2 = -inf; // the projections' extent
  for (const std::uint32_t i : spheres) {
    const Eigen::Vector3d p = e.position.Get(i);
    const double s1 = GridAxis::ProjectedCoordinate(p, v1, c1, box);
    const double s2 = GridAxis::ProjectedCoordinate(p, v2, c2, box);
    lo1 = std::min(lo1, s1), hi1 = std::max(hi1, s1), lo2 = std::min(lo2, s2), hi2 = std::max(hi2, s2);
  }
  const GridAxis a1 = MakeAxis(v1, c1, box, spacing, lo1, hi1);
  const GridAxis a2 = MakeAxis(v2, c2, box, spacing, lo2, hi2);

  std::vector<std::uint32_t> best(static_cast<std::size_t>(a1.count * a2.count), UINT32_MAX);
  std::vector<double> farthest(best.size(), -inf);
  for (const std::uint32_t i : spheres) {
    const Eigen::Vector3d p = e.position.Get(i);
    const double r = e.radius[i], s1 = a1.Coordinate(p, box), s2 = a2.Coordinate(p, box);
    const double along = p.dot(v0);
    const auto range = [r](const GridAxis& a, double s, long& first, long& last) {
      first = static_cast<long>(std::ceil((s - r - a.lower) / a.step));
      last = static_cast<long>(std::floor((s + r - a.lower) / a.step));
      if (!a.periodic) first = std::max(first, 0L), last = std::min(last, a.count - 1);
      else last = std::min(last, first + a.count - 1); // each node once
    };
    long f1, l1, f2, l2;
    range(a1, s1, f1, l1);
    range(a2, s2, f2, l2);
    for (long k1 = f1; k1 <= l1; ++k1)
      for (long k2 = f2; k2 <= l2; ++k2) {
        const long n1 = ((k1 % a1.count) + a1.count) % a1.count;
        const long n2 = ((k2 % a2.count) + a2.count) % a2.count;
        const double d1 = a1.Offset(s1, n1), d2 = a2.Offset(s2, n2);
        if (d1 * d1 + d2 * d2 >= r * r) continue; // the line misses the sphere
        const std::size_t node = static_cast<std::size_t>(n1 * a2.count + n2);
        if (along > farthest[node]) farthest[node] = along, best[node] = i;
      }
  }
  std::vector<std::uint32_t> surface;
  for (const std::uint32_t i : best)
    if (i != UINT32_MAX) surface.push_back(i);
  std::sort(surface.begin(), surface.end());
  surface.erase(std::unique(surface.begin(), surface.end()), surface.end());
  return surface;
}

} // namespace DEM
