#pragma once

#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace DEM {

// Loops over fewer items than this run on one thread: below it a parallel region costs more
// than it saves (and a tiny sample on a loaded machine pays the thread wake-ups every step).
constexpr long ParallelThreshold = 2048;

// Sum of term(i) for i in [0, n) over OpenMP threads, each adding a contiguous static block,
// the partial sums then added in thread order: the result is the same on every run for a fixed
// thread count (an OpenMP reduction clause does not promise that order).
template <class Term>
double ParallelSum(long n, Term&& term) {
  // A plain branch, not an `if` clause: libgomp still makes a futex call for a region whose
  // clause is false, which dominates the cost of a step on a tiny sample.
  if (n < ParallelThreshold) {
    double sum = 0.;
    for (long i = 0; i < n; ++i) sum += term(i);
    return sum;
  }
#ifdef _OPENMP
  const int slots = omp_get_max_threads() < 256 ? omp_get_max_threads() : 256;
#else
  const int slots = 1;
#endif
  double partial[256] = {}; // far more slots than cores; no allocation in the step loop
#pragma omp parallel num_threads(slots)
  {
    int id = 0, count = 1;
#ifdef _OPENMP
    id = omp_get_thread_num();
    count = omp_get_num_threads();
#endif
    const long chunk = (n + count - 1) / count;
    const long begin = id * chunk < n ? id * chunk : n;
    const long end = begin + chunk < n ? begin + chunk : n;
    double sum = 0.;
    for (long i = begin; i < end; ++i) sum += term(i);
    partial[id] = sum;
  }
  double total = 0.;
  for (int t = 0; t < slots; ++t) total += partial[t];
  return total;
}

} // namespace DEM
