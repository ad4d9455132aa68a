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

  // A periodic box: the reduced cell, and the domain's (SI, centred like the elements).
  DEM::PeriodicBox cell, box;
  cell.periodic = box.periodic = c.periodic;
  cell.lower = {c.xLo, c.yLo, c.zLo};
  box.lower = {(c.xLo - xc) * unit, (c.yLo - yc) * unit, (c.zLo - zc) * unit};
  for (int a = 0; a < 3; ++a) {
    cell.length[a] = c.Period(a);
    box.length[a] = c.Period(a) * unit;
  }
  Packing wrapped = p;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d w = cell.Wrapped({p.x[i], p.y[i], p.z[i]});
    wrapped.x[i] = w.x(), wrapped.y[i] = w.y(), wrapped.z[i] = w.z();
  }

  DEM::DiscreteDomain d;
  for (std::size_t i = 0; i < n; ++i)
    d.AddSphere(Eigen::Vector3d((wrapped.x[i] - xc) * unit, (wrapped.y[i] - yc) * unit,
                                (wrapped.z[i] - zc) * unit),
                p.radius[i] * unit, density);
  if (cell.Any()) d.SetPeriodicity(box);

  // Bonds at the contacts (across the periodic faces too), in increasing (i, j) order.
  const double tolerance = contactTolerance * rMean;
  std::vector<int> bonds(n, 0);
  DEM::NeighbourGrid grid;
  const std::vector<double>&x = wrapped.x, &y = wrapped.y, &z = wrapped.z;
  grid.Build(x, y, z, 2. * rMax + tolerance, cell);
  for (const auto& [i, j] : grid.Pairs(x, y, z, 2. * rMax + tolerance)) {
    const double gap = cell.Separation({x[i], y[i], z[i]}, {x[j], y[j], z[j]}).norm() -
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
  // Face sets at the walls (a periodic axis has none).
  if (!c.periodic[0]) {
    faceSet("xMin", [&](std::uint32_t i) { return x[i] - c.xLo; });
    faceSet("xMax", [&](std::uint32_t i) { return c.xHi - x[i]; });
  }
  if (c.kind == Container::Kind::Cylinder) {
    faceSet("radius", [&](std::uint32_t i) { return c.radius - std::hypot(y[i], z[i]); });
    return d;
  }
  if (!c.periodic[1]) {
    faceSet("yMin", [&](std::uint32_t i) { return y[i] - c.yLo; });
    faceSet("yMax", [&](std::uint32_t i) { return c.yHi - y[i]; });
  }
  if (!c.periodic[2]) {
    faceSet("zMin", [&](std::uint32_t i) { return z[i] - c.zLo; });
    faceSet("zMax", [&](std::uint32_t i) { return c.zHi - z[i]; });
  }
  return d;
}
