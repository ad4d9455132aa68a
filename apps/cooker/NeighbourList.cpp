#include "NeighbourList.hpp"

#include "GranOO/DEM/ParallelSum.hpp"
#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>

void NeighbourList::Build(const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& z, const std::vector<double>& radius,
                          double skin, const std::array<double, 3>& period,
                          const std::array<double, 3>& lower) {
  const std::size_t n = x.size();
  skin_ = skin;
  period_ = period;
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
  long cells[3];
  for (int a = 0; a < 3; ++a) {
    if (period[a] > 0.) {
      cells[a] = static_cast<long>(std::floor(period[a] / cell));
      if (cells[a] < 2)
        throw Util::Error("compaction: a period is shorter than twice the contact cut-off",
                          {}, "use a larger box or more elements");
      lo[a] = lower[a];
      inverseCell_[a] = static_cast<double>(cells[a]) / period[a];
    } else {
      inverseCell_[a] = 1. / cell;
      cells[a] = std::max(1L, static_cast<long>((hi[a] - lo[a]) * inverseCell_[a]) + 1);
    }
  }
  ox_ = lo[0], oy_ = lo[1], oz_ = lo[2];
  nx_ = cells[0], ny_ = cells[1], nz_ = cells[2];
  const long total = nx_ * ny_ * nz_;
  if (cellStart_.size() < static_cast<std::size_t>(total) + 1) {
    cellStart_.resize(total + 1);
    cellFill_.resize(total);
  }
  if (items_.size() != n) items_.resize(n), cellOf_.resize(n), count_.resize(n);
  std::fill(cellStart_.begin(), cellStart_.begin() + total + 1, 0u);
  const auto index = [](double v, double origin, double inverse, long count) {
    return std::clamp(static_cast<long>(std::floor((v - origin) * inverse)), 0L, count - 1);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const long cx = index(x[i], ox_, inverseCell_[0], nx_);
    const long cy = index(y[i], oy_, inverseCell_[1], ny_);
    const long cz = index(z[i], oz_, inverseCell_[2], nz_);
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

namespace {

// The runs [first, last] of cells next to cell c (itself included) along an axis of `count`
// cells: one clamped run, or along a periodic axis the distinct cells c - 1, c, c + 1 wrapped.
int NeighbourRuns(long c, long count, bool periodic, long first[3], long last[3]) {
  if (!periodic) {
    first[0] = std::max(0L, c - 1), last[0] = std::min(count - 1, c + 1);
    return 1;
  }
  if (count < 3) {
    first[0] = 0, last[0] = count - 1;
    return 1;
  }
  for (int k = 0; k < 3; ++k) first[k] = last[k] = (c - 1 + k + count) % count;
  return 3;
}

} // namespace

void NeighbourList::Fill(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& z, const std::vector<double>& radius,
                         bool& overflow) {
  const long n = static_cast<long>(x.size());
  const double skin = skin_;
  const std::uint32_t capacity = capacity_;
  const std::array<double, 3> period = period_;
  const std::array<double, 3> inverse = {period[0] > 0. ? 1. / period[0] : 0.,
                                         period[1] > 0. ? 1. / period[1] : 0.,
                                         period[2] > 0. ? 1. / period[2] : 0.};
  int overflowed = 0;
#pragma omp parallel for schedule(static) reduction(| : overflowed) if (n >= DEM::ParallelThreshold)
  for (long i = 0; i < n; ++i) {
    const long c = cellOf_[i];
    const long cx = c % nx_, cy = (c / nx_) % ny_, cz = c / (nx_ * ny_);
    const double xi = x[i], yi = y[i], zi = z[i], ri = radius[i];
    std::uint32_t* row = neighbour_.data() + static_cast<std::size_t>(i) * capacity;
    std::uint32_t k = 0;
    long xFirst[3], xLast[3], yFirst[3], yLast[3], zFirst[3], zLast[3];
    const int xRuns = NeighbourRuns(cx, nx_, period[0] > 0., xFirst, xLast);
    const int yRuns = NeighbourRuns(cy, ny_, period[1] > 0., yFirst, yLast);
    const int zRuns = NeighbourRuns(cz, nz_, period[2] > 0., zFirst, zLast);
    for (int zr = 0; zr < zRuns; ++zr)
      for (long oz = zFirst[zr]; oz <= zLast[zr]; ++oz)
        for (int yr = 0; yr < yRuns; ++yr)
          for (long oy = yFirst[yr]; oy <= yLast[yr]; ++oy)
            for (int xr = 0; xr < xRuns; ++xr) {
              const long rowCell = (oz * ny_ + oy) * nx_;
              // the cells of a run are contiguous in items_
              const long first = rowCell + xFirst[xr], last = rowCell + xLast[xr];
              for (std::uint32_t a = cellStart_[first]; a < cellStart_[last + 1]; ++a) {
                const std::uint32_t j = items_[a];
                if (j == static_cast<std::uint32_t>(i)) continue;
                double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
                dx -= period[0] * std::nearbyint(dx * inverse[0]);
                dy -= period[1] * std::nearbyint(dy * inverse[1]);
                dz -= period[2] * std::nearbyint(dz * inverse[2]);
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
