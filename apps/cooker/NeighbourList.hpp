#pragma once

#include <array>
#include <cstdint>
#include <vector>

// Verlet neighbour list over a cell grid, O(N): every pair (i, j) whose surfaces are closer than
// `skin` is listed, in both directions (j in i's row and i in j's row), so a force pass over
// rows writes only to its own element and runs in parallel without races, and in the same
// order whatever the thread count. Rows have a fixed capacity (grown, and the list rebuilt, on
// overflow), so building allocates nothing once the sizes are reached.
//
// The list stays valid while no element has moved more than (skin - 2 x radius growth) / 2
// since the build; NeedsRebuild() answers from the displacements the integrator tracks.
// Along an axis of positive `period` the cells tile the period from `lower` (the elements
// must lie in it), wrap around, and pairs are listed through their nearest image; the period
// must span at least two cells (2 x the largest cut-off).
class NeighbourList {
public:
  void Build(const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<double>& z, const std::vector<double>& radius, double skin,
             const std::array<double, 3>& period = {0., 0., 0.},
             const std::array<double, 3>& lower = {0., 0., 0.});

  std::uint32_t Count(std::size_t i) const { return count_[i]; }
  const std::uint32_t* Row(std::size_t i) const { return neighbour_.data() + i * capacity_; }
  double Skin() const { return skin_; }
  long Builds() const { return builds_; }
  std::size_t Pairs() const; // listed pairs (each counted once)

  // Positions and largest radius at the last build.
  const std::vector<double>& BuildX() const { return bx_; }
  const std::vector<double>& BuildY() const { return by_; }
  const std::vector<double>& BuildZ() const { return bz_; }
  double BuildRadiusMax() const { return buildRadiusMax_; }

private:
  void Fill(const std::vector<double>& x, const std::vector<double>& y,
            const std::vector<double>& z, const std::vector<double>& radius, bool& overflow);

  double skin_ = 0., buildRadiusMax_ = 0.;
  long builds_ = 0;
  std::uint32_t capacity_ = 24;
  std::vector<std::uint32_t> neighbour_, count_;
  // cell grid (counting sort of the elements by cell)
  double ox_ = 0., oy_ = 0., oz_ = 0.;
  std::array<double, 3> inverseCell_ = {1., 1., 1.}, period_ = {0., 0., 0.};
  long nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::uint32_t> cellStart_, cellFill_, items_, cellOf_;
  std::vector<double> bx_, by_, bz_;
};
