#include "SampleBuilder.hpp"

#include "GranOO/DEM/NeighbourGrid.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

DEM::DiscreteDomain SampleBuilder::Build(const Packing& p, const Container& c, double unit,
                                         double density, double contactTolerance,
                                         const FaceRule& rule) {
  const std::size_t n = p.Size();
  double rSum = 0., rMax = 0.;
  for (std::size_t i = 0; i < n; ++i) rSum += p.radius[i], rMax = std::max(rMax, p.radius[i]);
  const double rMean = rSum / static_cast<double>(n);
  const double xc = 0.5 * (c.xLo + c.xHi);
  const double yc = c.kind == Container::Kind::Box ? 0.5 * (c.yLo + c.yHi) : 0.;
  const double zc = c.kind == Container::Kind::Box ? 0.5 * (c.zLo + c.zHi) : 0.;

  DEM::DiscreteDomain d;
  for (std::size_t i = 0; i < n; ++i)
    d.AddSphere(Eigen::Vector3d((p.x[i] - xc) * unit, (p.y[i] - yc) * unit, (p.z[i] - zc) * unit),
                p.radius[i] * unit, density);

  // Bonds at the contacts, in increasing (i, j) order.
  const double tolerance = contactTolerance * rMean;
  std::vector<int> bonds(n, 0);
  DEM::NeighbourGrid grid;
  grid.Build(p.x, p.y, p.z, 2. * rMax + tolerance);
  for (const auto& [i, j] : grid.Pairs(p.x, p.y, p.z, 2. * rMax + tolerance)) {
    const double gap = std::sqrt((p.x[j] - p.x[i]) * (p.x[j] - p.x[i]) +
                                 (p.y[j] - p.y[i]) * (p.y[j] - p.y[i]) +
                                 (p.z[j] - p.z[i]) * (p.z[j] - p.z[i])) -
                       p.radius[i] - p.radius[j];
    if (gap < tolerance) d.AddBond(i, j), ++bonds[i], ++bonds[j];
  }

  // Face sets.
  const double band = rule.band * rMean;
  auto faceSet = [&](const char* id, auto distanceOf) {
    DEM::ElementSet& set = d.CreateElementSet(id);
    for (std::uint32_t i = 0; i < n; ++i)
      if (bonds[i] > 0 && distanceOf(i) - rule.radiusWeight * p.radius[i] < band) set.Add(i);
  };
  faceSet("xMin", [&](std::uint32_t i) { return p.x[i] - c.xLo; });
  faceSet("xMax", [&](std::uint32_t i) { return c.xHi - p.x[i]; });
  if (c.kind == Container::Kind::Cylinder) {
    faceSet("radius", [&](std::uint32_t i) { return c.radius - std::hypot(p.y[i], p.z[i]); });
  } else {
    faceSet("yMin", [&](std::uint32_t i) { return p.y[i] - c.yLo; });
    faceSet("yMax", [&](std::uint32_t i) { return c.yHi - p.y[i]; });
    faceSet("zMin", [&](std::uint32_t i) { return p.z[i] - c.zLo; });
    faceSet("zMax", [&](std::uint32_t i) { return c.zHi - p.z[i]; });
  }
  return d;
}
