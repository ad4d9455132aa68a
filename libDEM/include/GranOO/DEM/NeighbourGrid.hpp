#pragma once

#include "GranOO/DEM/PeriodicBox.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace DEM {

// Hashed cell grid over a set of points for O(N) neighbour search (linked cells): every pair
// closer than the cell size is found by looking at the 27 cells around each point. Cells are
// hashed into a table of about two buckets per point, so memory stays O(N) however far apart
// the points are (one fragment flung away costs one more bucket, not a coarser grid), and the
// points are sorted into compressed rows by bucket: building and querying allocate nothing once
// sized. Each point keeps its cell's key, so that a probe of a cell reads only that cell's
// points from a bucket that it shares with others: queries hold no state, and threads may
// query at once.
// In a periodic box the cells tile each period (their edge stretched to divide it), the cell
// indices wrap around, and distances are those of the nearest image; the cell size must then be
// at most half the period, so that a pair is near through one image only.
class NeighbourGrid {
public:
  // Builds the grid over x/y/z with cells of edge at least cellSize.
  void Build(const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<double>& z, double cellSize, const PeriodicBox& box = {});

  // Calls visit(i, j) once for every pair i < j whose centres are closer than maxDistance
  // (maxDistance <= the cell size given to Build), in a deterministic order; with part and
  // parts, only the share `part` of `parts` of the pairs (the shares partition them).
  template <class Visit>
  void ForEachPair(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& z, double maxDistance, Visit&& visit,
                   int part = 0, int parts = 1) const;

  // Calls visit(j) once for every point j whose centre is closer than distance to p (any
  // distance: the cells around p are probed as far as it reaches).
  template <class Visit>
  void ForEachNear(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& z, const Eigen::Vector3d& p, double distance,
                   Visit&& visit) const;

  // Pairs closer than maxDistance, as a sorted list (convenience for non-hot paths).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> Pairs(const std::vector<double>& x,
                                                             const std::vector<double>& y,
                                                             const std::vector<double>& z,
                                                             double maxDistance) const;

private:
  using Cell = std::array<long, 3>;
  Cell UnwrappedCellOf(const Eigen::Vector3d& p) const;
  Cell CellOf(double x, double y, double z) const; // wrapped into the period
  std::size_t BucketOf(const Cell& c) const;
  // 21 bits per axis: keys can only coincide for cells 2^21 cells apart, whose points the
  // distance test rejects.
  static std::uint64_t KeyOf(const Cell& c) {
    const auto bits = [](long v) { return static_cast<std::uint64_t>(v) & 0x1fffffULL; };
    return bits(c[0]) | bits(c[1]) << 21 | bits(c[2]) << 42;
  }
  // Scans the points of the cells [lo, hi] (inclusive, per axis).
  template <class Scan> void ForEachBucket(const Cell& lo, const Cell& hi, Scan&& scan) const;

  Eigen::Vector3d origin_;
  Eigen::Vector3d inverseCell_ = Eigen::Vector3d::Ones();
  Cell cells_ = {0, 0, 0}; // cells per period along each periodic axis (0: aperiodic)
  PeriodicBox box_;
  std::size_t mask_ = 0;
  std::vector<std::uint32_t> bucketStart_; // size buckets+1
  std::vector<std::uint32_t> items_;       // point indices sorted by bucket
  std::vector<std::uint64_t> keys_;        // per item, its cell's KeyOf
};

template <class Scan>
void NeighbourGrid::ForEachBucket(const Cell& lo, const Cell& hi, Scan&& scan) const {
  Cell last = hi; // along a periodic axis, at most one period of cells
  for (int a = 0; a < 3; ++a)
    if (cells_[a] > 0) last[a] = std::min(hi[a], lo[a] + cells_[a] - 1);
  const auto wrap = [&](long c, int a) {
    return cells_[a] > 0 ? ((c % cells_[a]) + cells_[a]) % cells_[a] : c;
  };
  for (long cz = lo[2]; cz <= last[2]; ++cz)
    for (long cy = lo[1]; cy <= last[1]; ++cy)
      for (long cx = lo[0]; cx <= last[0]; ++cx) {
        const Cell cell{wrap(cx, 0), wrap(cy, 1), wrap(cz, 2)};
        const std::size_t bucket = BucketOf(cell);
        const std::uint64_t key = KeyOf(cell);
        for (std::uint32_t b = bucketStart_[bucket]; b < bucketStart_[bucket + 1]; ++b)
          if (keys_[b] == key) scan(items_[b]);
      }
}

template <class Visit>
void NeighbourGrid::ForEachPair(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z, double maxDistance,
                                Visit&& visit, int part, int parts) const {
  const double max2 = maxDistance * maxDistance;
  const std::size_t share = (items_.size() + parts - 1) / parts;
  const std::size_t from = std::min(items_.size(), part * share);
  const std::size_t to = std::min(items_.size(), from + share);
  for (std::size_t a = from; a < to; ++a) {
    const std::uint32_t i = items_[a];
    const Cell c = CellOf(x[i], y[i], z[i]);
    ForEachBucket({c[0] - 1, c[1] - 1, c[2] - 1}, {c[0] + 1, c[1] + 1, c[2] + 1},
                  [&](std::uint32_t j) {
                    if (j <= i) return;
                    const double dx = box_.Reduce(0, x[j] - x[i]);
                    const double dy = box_.Reduce(1, y[j] - y[i]);
                    const double dz = box_.Reduce(2, z[j] - z[i]);
                    if (dx * dx + dy * dy + dz * dz < max2) visit(i, j);
                  });
  }
}

template <class Visit>
void NeighbourGrid::ForEachNear(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z, const Eigen::Vector3d& p,
                                double distance, Visit&& visit) const {
  const double d2 = distance * distance;
  const Cell lo = UnwrappedCellOf(p - Eigen::Vector3d::Constant(distance));
  const Cell hi = UnwrappedCellOf(p + Eigen::Vector3d::Constant(distance));
  ForEachBucket(lo, hi, [&](std::uint32_t j) {
    const double dx = box_.Reduce(0, x[j] - p.x()), dy = box_.Reduce(1, y[j] - p.y());
    const double dz = box_.Reduce(2, z[j] - p.z());
    if (dx * dx + dy * dy + dz * dz < d2) visit(j);
  });
}

} // namespace DEM
