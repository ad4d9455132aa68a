#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

namespace DEM {

// Uniform cell grid over a set of points for O(N) neighbour search (linked cells): every pair
// closer than the cell size is found by looking at the 27 cells around each point. Cells are
// sorted into compressed rows, so building and querying allocate nothing once sized.
class NeighbourGrid {
public:
  // Builds the grid over x/y/z with cells of edge >= cellSize.
  void Build(const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<double>& z, double cellSize);

  // Calls visit(i, j) once for every pair i < j whose centres are closer than maxDistance
  // (maxDistance <= the cell size given to Build). Pairs come in increasing (i, j) order of
  // cells, deterministically.
  template <class Visit>
  void ForEachPair(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& z, double maxDistance, Visit&& visit) const;

  // Pairs closer than maxDistance, as a sorted list (convenience for non-hot paths).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> Pairs(const std::vector<double>& x,
                                                             const std::vector<double>& y,
                                                             const std::vector<double>& z,
                                                             double maxDistance) const;

private:
  long CellOf(double x, double y, double z) const;
  Eigen::Vector3d origin_;
  double inverseCell_ = 1.;
  long nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::uint32_t> cellStart_; // size cells+1
  std::vector<std::uint32_t> items_;     // point indices sorted by cell
};

template <class Visit>
void NeighbourGrid::ForEachPair(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z, double maxDistance,
                                Visit&& visit) const {
  const double max2 = maxDistance * maxDistance;
  for (long cz = 0; cz < nz_; ++cz)
    for (long cy = 0; cy < ny_; ++cy)
      for (long cx = 0; cx < nx_; ++cx) {
        const long c = (cz * ny_ + cy) * nx_ + cx;
        for (std::uint32_t a = cellStart_[c]; a < cellStart_[c + 1]; ++a) {
          const std::uint32_t i = items_[a];
          for (long dz = -1; dz <= 1; ++dz)
            for (long dy = -1; dy <= 1; ++dy)
              for (long dx = -1; dx <= 1; ++dx) {
                const long ox = cx + dx, oy = cy + dy, oz = cz + dz;
                if (ox < 0 || oy < 0 || oz < 0 || ox >= nx_ || oy >= ny_ || oz >= nz_) continue;
                const long o = (oz * ny_ + oy) * nx_ + ox;
                for (std::uint32_t b = cellStart_[o]; b < cellStart_[o + 1]; ++b) {
                  const std::uint32_t j = items_[b];
                  if (j <= i) continue;
                  const double ddx = x[j] - x[i], ddy = y[j] - y[i], ddz = z[j] - z[i];
                  if (ddx * ddx + ddy * ddy + ddz * ddz < max2) visit(i, j);
                }
              }
        }
      }
}

} // namespace DEM
