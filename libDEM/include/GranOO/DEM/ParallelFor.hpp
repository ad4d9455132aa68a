#pragma once

#include "GranOO/DEM/ParallelSum.hpp"

namespace DEM {

// body(i) for i in [0, n), in static blocks over the OpenMP threads when n reaches
// ParallelThreshold, serially below it (see ParallelSum). body(i) must touch only item i.
template <class Body>
void ParallelFor(long n, Body&& body) {
  if (n < ParallelThreshold) {
    for (long i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) body(i);
}

} // namespace DEM
