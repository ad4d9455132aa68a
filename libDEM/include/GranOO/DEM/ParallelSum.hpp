#pragma once

#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace DEM {

// Loops over fewer items than this run on one thread: below it a parallel region costs more
// than it saves (and a tiny sample on a loaded machine pays the thread wake-ups every step).
constexpr long ParallelThreshold = 2048;

// Sum of block(begin, end) over contiguous static blocks of [0, n), one per OpenMP thread, the
// partial sums then added in thread order: the result is the same on every run for a fixed
// thread count (an OpenMP reduction clause does not promise that order). Below
// ParallelThreshold, one block on the calling thread.
template <class Block>
double ParallelBlockSum(long n, Block&& block) {
  // A plain branch, not an `if` clause: libgomp still makes a futex call for a region whose
  // clause is false, which dominates the cost of a step on a tiny sample.
  if (n < ParallelThreshold) return block(0L, n);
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
    partial[id] = block(begin, end);
  }
  double total = 0.;
  for (int t = 0; t < slots; ++t) total += partial[t];
  return total;
}

// Sum of term(i) for i in [0, n), each block adding its terms in order (ParallelBlockSum).
template <class Term>
double ParallelSum(long n, Term&& term) {
  return ParallelBlockSum(n, [&](long begin, long end) {
    double sum = 0.;
    for (long i = begin; i < end; ++i) sum += term(i);
    return sum;
  });
}

} // namespace DEM
