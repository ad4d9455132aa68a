#include "GranOO/DEM/SubsurfaceDamage.hpp"

#include "GranOO/DEM/BondClusters.hpp"
#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace DEM {

namespace {

constexpr int X = 0, Y = 1, Z = 2;

// The members of the largest bonded cluster.
std::vector<std::uint32_t> LargestCluster(const DiscreteDomain& domain,
                                          const std::vector<std::uint32_t>& members) {
  const BondClusters clusters = BondClusters::Of(domain, members);
  std::vector<std::uint32_t> block;
  if (clusters.Count() == 0) return block;
  const std::uint32_t largest = clusters.Largest();
  for (std::size_t k = 0; k < members.size(); ++k)
    if (clusters.label[k] == largest) block.push_back(members[k]);
  return block;
}

// Node index along a periodic grid axis (any integer k).
long Wrap(long k, long count) { return ((k % count) + count) % count; }

} // namespace

SubsurfaceDamage SubsurfaceDamage::Measure(const DiscreteDomain& domain,
                                           const std::vector<std::uint32_t>& members,
                                           double spacing, double probe) {
  const PeriodicBox& box = domain.Periodicity();
  if (!box.periodic[X] || !box.periodic[Z] || box.periodic[Y])
    throw Util::Error("subsurface damage: the block must be periodic along X and Z and not "
                      "along Y (periodicity '" + box.Axes() + "')",
                      {}, "cook it with 'granoo-lapping block' or 'cooker box --periodic xz'");
  if (!(spacing > 0.) || !std::isfinite(spacing) || !(probe >= 0.) || !std::isfinite(probe))
    throw Util::Error("subsurface damage: the grid spacing must be positive and the probe "
                      "radius positive or zero");
  std::vector<std::uint32_t> spheres;
  for (const std::uint32_t i : members)
    if (!domain.Elements().IsPlane(i)) spheres.push_back(i);
  const std::vector<std::uint32_t> block = LargestCluster(domain, spheres);
  if (block.empty()) throw Util::Error("subsurface damage: the set holds no sphere");
  SubsurfaceDamage damage;
  damage.blockElements_ = block.size();
  damage.MeasureSurface(domain, block, spacing, probe);
  std::vector<std::uint8_t> inBlock(domain.ElementCount(), 0);
  for (const std::uint32_t i : block) inBlock[i] = 1;
  damage.FindCracks(domain, inBlock);
  return damage;
}

void SubsurfaceDamage::MeasureSurface(const DiscreteDomain& domain,
                                      const std::vector<std::uint32_t>& block, double spacing,
                                      double probe) {
  const ElementArrays& e = domain.Elements();
  const PeriodicBox& box = e.periodicity;
  grid_.countX = std::max(1L, std::lround(box.length[X] / spacing));
  grid_.countZ = std::max(1L, std::lround(box.length[Z] / spacing));
  grid_.stepX = box.length[X] / static_cast<double>(grid_.countX);
  grid_.stepZ = box.length[Z] / static_cast<double>(grid_.countZ);
  grid_.lowerX = box.lower[X], grid_.lowerZ = box.lower[Z];
  const double inf = std::numeric_limits<double>::infinity();
  height_.assign(static_cast<std::size_t>(grid_.countX * grid_.countZ), inf);
  // Each element lowers the ball's stop on the lines within r + probe of its centre.
  for (const std::uint32_t i : block) {
    const Eigen::Vector3d p = box.Wrapped(e.position.Get(i));
    const double reach = e.radius[i] + probe;
    const long x0 = static_cast<long>(std::ceil((p[X] - reach - grid_.lowerX) / grid_.stepX));
    const long x1 = static_cast<long>(std::floor((p[X] + reach - grid_.lowerX) / grid_.stepX));
    const long z0 = static_cast<long>(std::ceil((p[Z] - reach - grid_.lowerZ) / grid_.stepZ));
    const long z1 = static_cast<long>(std::floor((p[Z] + reach - grid_.lowerZ) / grid_.stepZ));
    for (long kx = x0; kx <= std::min(x1, x0 + grid_.countX - 1); ++kx)
      for (long kz = z0; kz <= std::min(z1, z0 + grid_.countZ - 1); ++kz) {
        const double dx = p[X] - (grid_.lowerX + static_cast<double>(kx) * grid_.stepX);
        const double dz = p[Z] - (grid_.lowerZ + static_cast<double>(kz) * grid_.stepZ);
        // A line that only grazes the reach (tangent, to rounding) is a miss: whether it
        // touched would otherwise depend on how the compiler fused these products (found by
        // the clang build on the exactly tangent lines of a lattice).
        const double gap = reach * reach - dx * dx - dz * dz;
        if (gap <= 1e-12 * reach * reach) continue;
        double& h = height_[static_cast<std::size_t>(Wrap(kz, grid_.countZ) * grid_.countX +
                                                     Wrap(kx, grid_.countX))];
        h = std::min(h, p[Y] - std::sqrt(gap) + probe);
      }
  }
  double sum = 0.;
  std::size_t reached = 0;
  for (const double h : height_)
    if (h < inf) sum += h, ++reached;
  if (reached == 0)
    throw Util::Error("subsurface damage: no line of the surface grid meets the block", {},
                      "give a grid spacing below the elements' radius");
  mean_ = sum / static_cast<double>(reached);
  for (double& h : height_)
    if (h == inf) h = mean_;
  double squares = 0.;
  for (const double h : height_) squares += (h - mean_) * (h - mean_);
  rms_ = std::sqrt(squares / static_cast<double>(height_.size()));
  const auto [lowest, highest] = std::minmax_element(height_.begin(), height_.end());
  pv_ = *highest - *lowest;
}

double SubsurfaceDamage::Node(long kx, long kz) const {
  return height_[static_cast<std::size_t>(Wrap(kz, grid_.countZ) * grid_.countX +
                                          Wrap(kx, grid_.countX))];
}

double SubsurfaceDamage::Height(double x, double z) const {
  const double u = (x - grid_.lowerX) / grid_.stepX, v = (z - grid_.lowerZ) / grid_.stepZ;
  const double fu = std::floor(u), fv = std::floor(v);
  const double tu = u - fu, tv = v - fv;
  const long kx = static_cast<long>(fu), kz = static_cast<long>(fv);
  return (1. - tu) * ((1. - tv) * Node(kx, kz) + tv * Node(kx, kz + 1)) +
         tu * ((1. - tv) * Node(kx + 1, kz) + tv * Node(kx + 1, kz + 1));
}

void SubsurfaceDamage::FindCracks(const DiscreteDomain& domain,
                                  const std::vector<std::uint8_t>& inBlock) {
  const BondArrays& b = domain.Bonds();
  const ElementArrays& e = domain.Elements();
  for (std::uint32_t k = 0; k < b.Size(); ++k) {
    if (!b.broken[k] || !inBlock[b.first[k]] || !inBlock[b.second[k]]) continue;
    Crack crack;
    crack.bond = k;
    crack.position = e.periodicity.Wrapped(e.position.Get(b.first[k]) +
                                           0.5 * e.Separation(b.first[k], b.second[k]));
    const double depth = crack.position[Y] - Height(crack.position[X], crack.position[Z]);
    crack.depth = std::max(0., depth);
    if (depth < 0.) ++clipped_;
    cracks_.push_back(crack);
  }
}

std::vector<double> SubsurfaceDamage::Depths() const {
  std::vector<double> depths;
  depths.reserve(cracks_.size());
  for (const Crack& c : cracks_) depths.push_back(c.depth);
  return depths;
}

} // namespace DEM
