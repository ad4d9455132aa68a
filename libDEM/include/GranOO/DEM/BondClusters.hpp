#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <cstdint>
#include <vector>

namespace DEM {

// The clusters of a set of elements that intact bonds hold together (thesis Appendix I, the
// detection of wear particles), by union-find over the bonds whose two ends are members: each
// bond is visited once, O(N + M). Clusters are numbered by their first member in `members`'
// order, so the result does not depend on the order of the bonds.
struct BondClusters {
  std::vector<std::uint32_t> label; // per member (same order), its cluster, 0..Count()-1
  std::vector<std::uint32_t> size;  // per cluster, its member count

  std::size_t Count() const { return size.size(); }
  // The largest cluster; of equal ones, the lowest numbered.
  std::uint32_t Largest() const;

  static BondClusters Of(const DiscreteDomain& domain, const std::vector<std::uint32_t>& members);
};

} // namespace DEM
