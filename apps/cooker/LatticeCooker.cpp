#include "LatticeCooker.hpp"

#include "GranOO/DEM/NeighbourGrid.hpp"
#include "GranOO/Util/Error.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace {

using Inside = std::function<bool(const Eigen::Vector3d& centre, double r)>;

constexpr double FccFraction = 0.74048; // pi / (3 sqrt 2): volume fraction of the FCC packing

// FCC sites (nearest-neighbour distance 2r) covering [-half, half], kept when inside().
std::vector<Eigen::Vector3d> FccSites(const Eigen::Vector3d& half, double r, const Inside& inside) {
  const double a = 2. * std::sqrt(2.) * r; // cubic cell edge
  const Eigen::Vector3d basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Eigen::Vector3d> sites;
  const Eigen::Vector3i n = (half / a).array().ceil().cast<int>() + 1;
  for (int k = -n.z(); k <= n.z(); ++k)
    for (int j = -n.y(); j <= n.y(); ++j)
      for (int i = -n.x(); i <= n.x(); ++i)
        for (const auto& b : basis) {
          const Eigen::Vector3d p = a * (Eigen::Vector3d(i, j, k) + b);
          if (inside(p, r)) sites.push_back(p);
        }
  return sites;
}

// Sphere radius for which about `count` FCC sites fit: start from the packing fraction, then
// correct by the count actually obtained (a few passes converge to within a few percent).
double RadiusForCount(double volume, int count, const Eigen::Vector3d& half, const Inside& inside) {
  double r = std::cbrt(FccFraction * volume / (count * 4. / 3. * M_PI));
  for (int pass = 0; pass < 4; ++pass) {
    const auto got = static_cast<double>(FccSites(half, r, inside).size());
    if (got == 0.) break;
    r *= std::cbrt(got / count);
  }
  return r;
}

void CheckPositive(double value, const std::string& what) {
  if (!(value > 0.) || !std::isfinite(value))
    throw Util::Error(what + " must be positive and finite, got " + std::to_string(value));
}

void BondTouching(DEM::DiscreteDomain& d, double r) {
  DEM::NeighbourGrid grid;
  const auto& p = d.Elements().position;
  grid.Build(p.x, p.y, p.z, 2.2 * r);
  for (const auto& [i, j] : grid.Pairs(p.x, p.y, p.z, 2. * r * (1. + 1e-6))) d.AddBond(i, j);
}

// Elements whose coordinate `axis` lies within half a radius of the extreme layer.
void AddFaceSet(DEM::DiscreteDomain& d, const std::string& id, int axis, bool maxSide, double r) {
  const auto& p = d.Elements().position;
  const std::vector<double>& c = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
  const double extreme = maxSide ? *std::max_element(c.begin(), c.end())
                                 : *std::min_element(c.begin(), c.end());
  DEM::ElementSet& set = d.CreateElementSet(id);
  for (std::uint32_t i = 0; i < c.size(); ++i)
    if (std::abs(c[i] - extreme) < 0.5 * r) set.Add(i);
}

DEM::DiscreteDomain Fill(const std::vector<Eigen::Vector3d>& sites, double r, double density) {
  if (sites.size() < 2)
    throw Util::Error("the shape holds fewer than two elements", {},
                      "increase --count or the shape's size");
  DEM::DiscreteDomain d;
  for (const auto& s : sites) d.AddSphere(s, r, density);
  BondTouching(d, r);
  return d;
}

} // namespace

DEM::DiscreteDomain LatticeCooker::Chain(int count, double radius, double density) {
  if (count < 2) throw Util::Error("a chain needs at least 2 elements, got " + std::to_string(count));
  CheckPositive(radius, "--radius");
  CheckPositive(density, "--density");
  DEM::DiscreteDomain d;
  for (int i = 0; i < count; ++i) d.AddSphere(Eigen::Vector3d(2. * radius * i, 0, 0), radius, density);
  for (int i = 0; i + 1 < count; ++i) d.AddBond(i, i + 1);
  d.CreateElementSet("xMin").Add(0);
  d.CreateElementSet("xMax").Add(count - 1);
  return d;
}

DEM::DiscreteDomain LatticeCooker::Cylinder(double length, double radius, int count, double density) {
  CheckPositive(length, "--length");
  CheckPositive(radius, "--radius");
  CheckPositive(density, "--density");
  if (count < 2) throw Util::Error("--count must be at least 2, got " + std::to_string(count));
  const Inside inside = [&](const Eigen::Vector3d& p, double r) {
    return std::abs(p.x()) <= 0.5 * length - r + 1e-12 * length &&
           std::hypot(p.y(), p.z()) <= radius - r + 1e-12 * radius;
  };
  const Eigen::Vector3d half(0.5 * length, radius, radius);
  const double r = RadiusForCount(M_PI * radius * radius * length, count, half, inside);
  DEM::DiscreteDomain d = Fill(FccSites(half, r, inside), r, density);
  AddFaceSet(d, "xMin", 0, false, r);
  AddFaceSet(d, "xMax", 0, true, r);
  DEM::ElementSet& lateral = d.CreateElementSet("radius");
  const auto& p = d.Elements().position;
  double outer = 0.;
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) outer = std::max(outer, std::hypot(p.y[i], p.z[i]));
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    if (std::hypot(p.y[i], p.z[i]) > outer - r) lateral.Add(i);
  return d;
}

DEM::DiscreteDomain LatticeCooker::Box(const Eigen::Vector3d& size, int count, double density) {
  for (int a = 0; a < 3; ++a) CheckPositive(size[a], "--size");
  CheckPositive(density, "--density");
  if (count < 2) throw Util::Error("--count must be at least 2, got " + std::to_string(count));
  const Eigen::Vector3d half = 0.5 * size;
  const Inside inside = [&](const Eigen::Vector3d& p, double r) {
    return ((p.cwiseAbs().array() - (half.array() - r)) <= 1e-12 * size.maxCoeff()).all();
  };
  const double r = RadiusForCount(size.prod(), count, half, inside);
  DEM::DiscreteDomain d = Fill(FccSites(half, r, inside), r, density);
  const char* names[3][2] = {{"xMin", "xMax"}, {"yMin", "yMax"}, {"zMin", "zMax"}};
  for (int a = 0; a < 3; ++a) {
    AddFaceSet(d, names[a][0], a, false, r);
    AddFaceSet(d, names[a][1], a, true, r);
  }
  return d;
}
