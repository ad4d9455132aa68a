#pragma once

#include "GranOO/DEM/EquivalentCylinder.hpp"

#include <cstdint>

namespace Plugins {

// The equivalent cylinder last computed by UpdateDiscreteShape, shared with the sensors as
// the problem's service problem.Service<DiscreteShape>(). valid is false until
// UpdateDiscreteShape has run once in this problem.
struct DiscreteShape {
  bool valid = false;
  std::int64_t iteration = -1;
  DEM::EquivalentCylinder cylinder;
};

} // namespace Plugins
