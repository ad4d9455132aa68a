#pragma once

#include "Container.hpp"
#include "Packing.hpp"
#include "Random.hpp"

#include <cstddef>
#include <vector>

// Initial states of a compaction (reduced units): radii drawn from the uniform law of
// dispersion chi (thesis eq 3.6) and centres on a regular ("parallelepiped") grid, every element
// given a small random velocity so that the grid's symmetry breaks at once.
struct GridPlacement {
  // n base radii, uniform on [1 - chi/2, 1 + chi/2] (mean 1, (Rmax - Rmin) / mean = chi).
  static std::vector<double> DrawRadii(std::size_t n, double chi, Random& random);

  // A column: a body-centred grid (square layers of spacing a, every other one shifted by a/2,
  // layers a/2 apart: a parallelepiped lattice whose nearest sites are `spacing` apart) covering
  // the container's cross-section at least rMax from the lateral walls, stacked along x from
  // xLo + rMax; the first radii.size() sites take the radii in order. Returns the top of the
  // column (the highest centre + rMax).
  static double Column(Packing& packing, const Container& container,
                       const std::vector<double>& radii, double spacing, double speed,
                       Random& random);

  // The whole container: the largest grid spacing whose sites (at least rMax from every wall)
  // number at least radii.size(); as many sites as radii are drawn at random among them.
  // Returns the spacing.
  static double Fill(Packing& packing, const Container& container,
                     const std::vector<double>& radii, double speed, Random& random);

  // Mass 4/3 pi rho r^3 with rho = 3 / (4 pi): a sphere of radius 1 has mass 1.
  static void SetMasses(Packing& packing);
};
