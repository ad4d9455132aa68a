#pragma once

// Test sample shared by the dynamics tests: an n x n x n cubic lattice of spheres of radius r,
// centres disordered by 5% of r, densities spread by +-20%, each tied to its six neighbours by
// a plain bond, with random linear (1e-2 m/s) and angular (10 rad/s) velocities.

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <random>

inline DEM::DiscreteDomain DisorderedCubicSample(int n, unsigned seed) {
  using Eigen::Vector3d;
  const double r = 1e-3;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  DEM::DiscreteDomain d;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        d.AddSphere(2. * r * Vector3d(i, j, k) + 0.05 * r * Vector3d(u(rng), u(rng), u(rng)), r,
                    2500. * (1. + 0.2 * u(rng)));
  auto at = [n](int i, int j, int k) { return static_cast<std::uint32_t>((i * n + j) * n + k); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        if (i + 1 < n) d.AddBond(at(i, j, k), at(i + 1, j, k));
        if (j + 1 < n) d.AddBond(at(i, j, k), at(i, j + 1, k));
        if (k + 1 < n) d.AddBond(at(i, j, k), at(i, j, k + 1));
      }
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) {
    d.Elements().velocity.Set(i, 1e-2 * Vector3d(u(rng), u(rng), u(rng)));
    d.Elements().angularVelocity.Set(i, 10. * Vector3d(u(rng), u(rng), u(rng)));
  }
  return d;
}

// The sets Bottom (the spheres of k = 0) and Top (k = n - 1) of DisorderedCubicSample(n, ...).
inline void AddBottomAndTop(DEM::DiscreteDomain& d, int n) {
  auto& bottom = d.CreateElementSet("Bottom");
  auto& top = d.CreateElementSet("Top");
  const auto side = static_cast<std::uint32_t>(n);
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) {
    if (i % side == 0) bottom.Add(i);
    if (i % side == side - 1) top.Add(i);
  }
}
