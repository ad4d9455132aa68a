#pragma once

#include <cstddef>

namespace DEM {

class DiscreteDomain;

// The memory of a domain's structure-of-arrays storage (docs/scaling.md): the bytes one element
// and one bond add to the arrays of the step (their entry sizes: ElementArrays::ForEachArray,
// BondArrays::ForEachArray, the columns of the domain's bond laws and the adjacency), and the
// bytes those arrays hold now (their capacities). Not counted: the laws' and plugins'
// scratch, the contacts and the sets.
struct StorageBytes {
  std::size_t perElement = 0, perBond = 0; // bytes
  std::size_t held = 0;                    // bytes the element and bond arrays hold now

  static StorageBytes Of(const DiscreteDomain& domain);
};

} // namespace DEM
