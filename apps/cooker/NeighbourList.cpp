#include "NeighbourList.hpp"

#include "GranOO/DEM/ParallelSum.hpp"

#include <algorithm>
#include <cmath>

void NeighbourList::Build(const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& z, const std::vector<double>& radius,
                          double skin) {
  const std::size_t n = x.size();
  skin_ = skin;
  ++builds_;
  bx_ = x, by_ = y, bz_ = z; // same sizes after the first build: no allocation
  double rMax = 0.;
  double lo[3] = {0., 0., 0.}, hi[3] = {0., 0., 0.};
  if (n > 0) {
    lo[0] = hi[0] = x[0], lo[1] = hi[1] = y[0], lo[2] = hi[2] = z[0];
  }
  for (std::size_t i = 0; i < n; ++i) {
    rMax = std::max(rMax, radius[i]);
    lo[0] = std::min(lo[0], x[i]), hi[0] = std::max(hi[0], x[i]);
    lo[1] = std::min(lo[1], y[i]), hi[1] = std::max(hi[1], y[i]);
    lo[2] = std::min(lo[2], z[i]), hi[2] = std::max(hi[2], z[i]);
  }
  buildRadiusMax_ = rMax;
  // Cells of edge >= the largest cut-off 2 rMax + skin: neighbours lie in the 27 cells around.
  const double cell = 2. * rMax + skin;
  inverseCell_ = 1. / cell;
  ox_ = lo[0], oy_ = lo[1], oz_ = lo[2];
  auto cells = [&](int a) { return std::max(1L, static_cast<long>((hi[a] - lo[a]) * inverseCell_) + 1); };
  nx_ = cells(0), ny_ = cells(1), nz_ = cells(2);
  const long total = nx_ * ny_ * nz_;
  if (cellStart_.size() < static_cast<std::size_t>(total) + 1) {
    cellStart_.resize(total + 1);
    cellFill_.resize(total);
  }
  if (items_.size() != n) items_.resize(n), cellOf_.resize(n), count_.resize(n);
  std::fill(cellStart_.begin(), cellStart_.begin() + total + 1, 0u);
  for (std::size_t i = 0; i < n; ++i) {
    const long cx = std::min(nx_ - 1, static_cast<long>((x[i] - ox_) * inverseCell_));
    const long cy = std::min(ny_ - 1, static_cast<long>((y[i] - oy_) * inverseCell_));
    const long cz = std::min(nz_ - 1, static_cast<long>((z[i] - oz_) * inverseCell_));
    const long c = (cz * ny_ + cy) * nx_ + cx;
    cellOf_[i] = static_cast<std::uint32_t>(c);
    ++cellStart_[c + 1];
  }
  for (long c = 0; c < total; ++c) cellStart_[c + 1] += cellStart_[c];
  std::copy(cellStart_.begin(), cellStart_.begin() + total, cellFill_.begin());
  for (std::size_t i = 0; i < n; ++i) items_[cellFill_[cellOf_[i]]++] = static_cast<std::uint32_t>(i);

  for (;;) {
    if (neighbour_.size() < n * capacity_) neighbour_.resize(n * capacity_);
    bool overflow = false;
    Fill(x, y, z, radius, overflow);
    if (!overflow) break;
    capacity_ *= 2;
  }
}

void NeighbourList::Fill(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& z, const std::vector<double>& radius,
                         bool& overflow) {
  const long n = static_cast<long>(x.size());
  const double skin = skin_;
  const std::uint32_t capacity = capacity_;
  int overflowed = 0;
#pragma omp parallel for schedule(static) reduction(| : overflowed) if (n >= DEM::ParallelThreshold)
  for (long i = 0; i < n; ++i) {
    const long c = cellOf_[i];
    const long cx = c % nx_, cy = (c / nx_) % ny_, cz = c / (nx_ * ny_);
    const double xi = x[i], yi = y[i], zi = z[i], ri = radius[i];
    std::uint32_t* row = neighbour_.data() + static_cast<std::size_t>(i) * capacity;
    std::uint32_t k = 0;
    for (long oz = std::max(0L, cz - 1); oz <= std::min(nz_ - 1, cz + 1); ++oz)
      for (long oy = std::max(0L, cy - 1); oy <= std::min(ny_ - 1, cy + 1); ++oy) {
        const long rowCell = (oz * ny_ + oy) * nx_;
        const long first = rowCell + std::max(0L, cx - 1), last = rowCell + std::min(nx_ - 1, cx + 1);
        // the cells first..last are contiguous in items_
        for (std::uint32_t a = cellStart_[first]; a < cellStart_[last + 1]; ++a) {
          const std::uint32_t j = items_[a];
          if (j == static_cast<std::uint32_t>(i)) continue;
          const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
          const double cut = ri + radius[j] + skin;
          if (dx * dx + dy * dy + dz * dz < cut * cut) {
            if (k < capacity) row[k] = j;
            ++k;
          }
        }
      }
    if (k > capacity) overflowed = 1, k = capacity;
    count_[i] = k;
  }
  overflow = overflowed != 0;
}

std::size_t NeighbourList::Pairs() const {
  std::size_t total = 0;
  for (auto c : count_) total += c;
  return total / 2;
}
