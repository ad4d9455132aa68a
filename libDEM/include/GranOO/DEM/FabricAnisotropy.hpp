#pragma once

#include "GranOO/DEM/GeodesicSphere.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace DEM {

// Geometric anisotropy of a set of contact directions (thesis §3.3.3, eq 3.7; GAP-18:
// docs/decisions.md, Sample construction).
//
// Each contact (an unoriented direction, the unit vector between two centres) is counted in
// BOTH antipodal facets of a geodesic sphere, half a count each, so the measure does not depend
// on which element of a pair comes first. With M contacts, the frequency of facet i is
// f_i = count_i / (2M), and
//
//   e = (1/N) sum_i (f_i - p_i)^2,    p_i = Omega_i / (4 pi)                 (thesis eq 3.7)
//
// where N = 320 and p_i is the facet's share of the sphere: eq 3.7 writes 1/N, which is p_i for
// equal facets; the geodesic facets' solid angles spread by 8.6%, and with 1/N that spread
// alone would add a floor of 7.3e-8 (as much as the noise of 20,000 random contacts), so the
// expected frequency of each facet is used instead.
//
// Noise(): the expectation of e for M independent uniformly random directions counted this
// way, (1 - 2 sum_i p_i^2) / (2 N M) ~ (1 - 2/N) / (2 N M). (Counting each contact once, in one
// facet, would double it: (1 - 1/N) / (N M).) For random directions e / Noise() follows a
// chi-square law with N/2 - 1 = 159 degrees of freedom divided by its mean: 1 +- 0.112.
class FabricAnisotropy {
public:
  explicit FabricAnisotropy(const GeodesicSphere& sphere = GeodesicSphere::Standard());

  void Clear();
  // One contact along direction (any non-zero vector; its sign does not matter).
  void Add(const Eigen::Vector3d& direction);
  std::size_t ContactCount() const { return contacts_; }
  // Half-counts per facet (2 per contact in all).
  const std::vector<std::uint64_t>& Counts() const { return counts_; }

  double Value() const; // e, eq 3.7; 0 without contacts
  double Noise() const; // e_noise for ContactCount() random contacts; +inf without contacts
  static double NoiseFor(std::size_t contacts, const GeodesicSphere& sphere);

private:
  const GeodesicSphere* sphere_;
  std::vector<std::uint64_t> counts_;
  std::size_t contacts_ = 0;
};

} // namespace DEM
