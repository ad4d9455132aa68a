#include "GranOO/DEM/NeighbourGrid.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace DEM {

void NeighbourGrid::Build(const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& z, double cellSize, const PeriodicBox& box) {
  if (!(cellSize > 0.) || !std::isfinite(cellSize))
    throw Util::Error("neighbour grid cell size must be positive and finite");
  const std::size_t n = x.size();
  origin_ = Eigen::Vector3d::Zero();
  if (n > 0)
    origin_ = {*std::min_element(x.begin(), x.end()), *std::min_element(y.begin(), y.end()),
               *std::min_element(z.begin(), z.end())};
  box_ = box;
  for (int a = 0; a < 3; ++a) {
    cells_[a] = 0;
    inverseCell_[a] = 1. / cellSize;
    if (!box.periodic[a]) continue;
    if (!(2. * cellSize <= box.length[a]))
      throw Util::Error("neighbour search: the period along " +
                        PeriodicBox::AxisName(a) +
                        " is shorter than twice the search distance");
    cells_[a] = static_cast<long>(std::floor(box.length[a] / cellSize));
    inverseCell_[a] = static_cast<double>(cells_[a]) / box.length[a];
    origin_[a] = box.lower[a];
  }
  std::size_t buckets = 1;
  while (buckets < 2 * n) buckets <<= 1; // about two buckets per point, a power of two
  mask_ = buckets - 1;
  bucketStart_.assign(buckets + 1, 0);
  items_.resize(n);
  keys_.resize(n);
  std::vector<std::uint32_t>& fill = bucketStart_; // counts, then prefix sums, in place
  for (std::size_t i = 0; i < n; ++i) ++fill[BucketOf(CellOf(x[i], y[i], z[i])) + 1];
  for (std::size_t b = 0; b < buckets; ++b) fill[b + 1] += fill[b];
  std::vector<std::uint32_t> next(bucketStart_.begin(), bucketStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Cell c = CellOf(x[i], y[i], z[i]);
    const std::uint32_t at = next[BucketOf(c)]++;
    items_[at] = static_cast<std::uint32_t>(i);
    keys_[at] = KeyOf(c);
  }
}

NeighbourGrid::Cell NeighbourGrid::UnwrappedCellOf(const Eigen::Vector3d& p) const {
  Cell c;
  for (int a = 0; a < 3; ++a)
    c[a] = static_cast<long>(std::floor((p[a] - origin_[a]) * inverseCell_[a]));
  return c;
}

NeighbourGrid::Cell NeighbourGrid::CellOf(double x, double y, double z) const {
  Cell c = UnwrappedCellOf({x, y, z});
  for (int a = 0; a < 3; ++a)
    if (cells_[a] > 0) c[a] = ((c[a] % cells_[a]) + cells_[a]) % cells_[a];
  return c;
}

// Three large primes mixed by xor (Teschner et al. 2003), folded into the table.
std::size_t NeighbourGrid::BucketOf(const Cell& c) const {
  const auto h = static_cast<std::uint64_t>(c[0]) * 73856093ULL ^
                 static_cast<std::uint64_t>(c[1]) * 19349663ULL ^
                 static_cast<std::uint64_t>(c[2]) * 83492791ULL;
  return static_cast<std::size_t>((h ^ (h >> 29)) & mask_);
}

std::vector<std::pair<std::uint32_t, std::uint32_t>>
NeighbourGrid::Pairs(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& z, double maxDistance) const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  ForEachPair(x, y, z, maxDistance,
              [&](std::uint32_t i, std::uint32_t j) { pairs.emplace_back(i, j); });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

} // namespace DEM
