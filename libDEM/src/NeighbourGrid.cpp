#include "GranOO/DEM/NeighbourGrid.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>

namespace DEM {

void NeighbourGrid::Build(const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& z, double cellSize) {
  if (!(cellSize > 0.) || !std::isfinite(cellSize))
    throw Util::Error("neighbour grid cell size must be positive and finite");
  const std::size_t n = x.size();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(0.), hi = lo;
  if (n > 0) {
    lo = {*std::min_element(x.begin(), x.end()), *std::min_element(y.begin(), y.end()),
          *std::min_element(z.begin(), z.end())};
    hi = {*std::max_element(x.begin(), x.end()), *std::max_element(y.begin(), y.end()),
          *std::max_element(z.begin(), z.end())};
  }
  origin_ = lo;
  inverseCell_ = 1. / cellSize;
  // Cap the cell count at ~8 per point so a sparse cloud cannot exhaust memory.
  const double limit = std::max<double>(8. * static_cast<double>(n), 1.);
  auto cells = [&](double extent) { return std::max(1L, static_cast<long>(extent * inverseCell_) + 1); };
  nx_ = cells(hi.x() - lo.x()), ny_ = cells(hi.y() - lo.y()), nz_ = cells(hi.z() - lo.z());
  while (static_cast<double>(nx_) * ny_ * nz_ > limit) {
    inverseCell_ *= 0.5;
    nx_ = cells(hi.x() - lo.x()), ny_ = cells(hi.y() - lo.y()), nz_ = cells(hi.z() - lo.z());
  }
  const long total = nx_ * ny_ * nz_;
  cellStart_.assign(total + 1, 0);
  items_.resize(n);
  for (std::size_t i = 0; i < n; ++i) ++cellStart_[CellOf(x[i], y[i], z[i]) + 1];
  for (long c = 0; c < total; ++c) cellStart_[c + 1] += cellStart_[c];
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    items_[fill[CellOf(x[i], y[i], z[i])]++] = static_cast<std::uint32_t>(i);
}

long NeighbourGrid::CellOf(double x, double y, double z) const {
  auto index = [&](double v, double o, long count) {
    return std::clamp(static_cast<long>((v - o) * inverseCell_), 0L, count - 1);
  };
  return (index(z, origin_.z(), nz_) * ny_ + index(y, origin_.y(), ny_)) * nx_ +
         index(x, origin_.x(), nx_);
}

std::vector<std::pair<std::uint32_t, std::uint32_t>>
NeighbourGrid::Pairs(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& z, double maxDistance) const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  ForEachPair(x, y, z, maxDistance, [&](std::uint32_t i, std::uint32_t j) { pairs.emplace_back(i, j); });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

} // namespace DEM
