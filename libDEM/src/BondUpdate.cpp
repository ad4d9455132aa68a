#include "GranOO/DEM/BondUpdate.hpp"

#include "GranOO/DEM/ParallelSum.hpp"

#include <cmath>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace DEM {

namespace {

int ThreadCount() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int ThreadId() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

// Bonds [begin, end): each law's pass over its bonds, then the failures. Every write is to
// the bond's own slots (DiscreteDomain::Break included), so blocks run in parallel without races.
void EvaluateBlock(DiscreteDomain& domain, const std::vector<BondPass>& passes,
                   const BondUpdate::Options& options, long begin, long end, BondEnergy& sum) {
  BondArrays& b = domain.Bonds();
  for (const BondPass& pass : passes) b.laws.Get(pass.law).Compute(pass, begin, end, sum);
  if (!options.allowFailure) return;
  // A law that cannot break leaves its stress ratio at 0; beams: eqs 3.21-3.23. A vectorised
  // scan first: breaks are rare.
  const double* ratio = b.stressRatio.data();
  double largest = 0.;
#pragma omp simd reduction(max : largest)
  for (long l = begin; l < end; ++l) largest = std::max(largest, ratio[l]);
  if (largest < 1.) return;
  for (long l = begin; l < end; ++l) {
    const auto i = static_cast<std::uint32_t>(l);
    if (!b.broken[i] && b.stressRatio[i] >= 1.) domain.Break(i);
  }
}

void StoreEnergy(DiscreteDomain& domain, const std::vector<BondEnergy>& sums) {
  EnergyAccount& acc = domain.energy;
  acc.tension = acc.bending = acc.torsion = acc.spring = 0.;
  for (const BondEnergy& s : sums) { // fixed order: deterministic for a fixed thread count
    acc.spring += s.spring;
    acc.tension += s.tension;
    acc.bending += s.bending;
    acc.torsion += s.torsion;
  }
}

// Adds to element i the responses of its intact incident bonds.
inline void GatherOne(const DiscreteDomain::Adjacency& adj, const BondArrays& b, ElementArrays& e,
                      long i) {
  double fx = 0., fy = 0., fz = 0., tx = 0., ty = 0., tz = 0.;
  for (std::uint32_t k = adj.start[i]; k < adj.start[i + 1]; ++k) {
    const std::uint32_t j = adj.bond[k];
    if (b.broken[j]) continue;
    if (!adj.second[k]) { // read in order, rather than first[j] at random
      fx += b.force1.x[j], fy += b.force1.y[j], fz += b.force1.z[j];
      tx += b.torque1.x[j], ty += b.torque1.y[j], tz += b.torque1.z[j];
    } else {
      fx -= b.force1.x[j], fy -= b.force1.y[j], fz -= b.force1.z[j];
      tx += b.torque2.x[j], ty += b.torque2.y[j], tz += b.torque2.z[j];
    }
  }
  e.force.x[i] += fx, e.force.y[i] += fy, e.force.z[i] += fz;
  e.torque.x[i] += tx, e.torque.y[i] += ty, e.torque.z[i] += tz;
}

// The pass of each law that some bond carries, in id order.
std::vector<BondPass>& PassesOf(DiscreteDomain& domain, bool energy) {
  const ElementArrays& e = domain.Elements();
  BondArrays& b = domain.Bonds();
  const std::vector<std::size_t>& count = domain.BondLawCounts();
  static thread_local std::vector<BondPass> passes; // capacity kept: no allocation per step
  passes.clear();
  for (std::size_t id = 1; id < count.size(); ++id) {
    if (count[id] == 0) continue;
    const auto law = static_cast<std::uint8_t>(id);
    passes.push_back({e, b, law, count[id] == b.Size(), energy, domain.timeStep});
    b.laws.Get(law).Prepare(passes.back());
  }
  return passes;
}

} // namespace

void BondUpdate::Apply(DiscreteDomain& domain, const Options& options) {
  const DiscreteDomain::Adjacency& adj = domain.GetAdjacency();
  ElementArrays& e = domain.Elements();
  BondArrays& b = domain.Bonds();
  const long bonds = static_cast<long>(b.Size()), elements = static_cast<long>(e.Size());
  const std::vector<BondPass>& passes = PassesOf(domain, options.computeEnergy);
  // One energy slot per OpenMP thread. The parallel region reaches the calling thread's
  // scratch through `passes` and `sums`, never through the thread_locals (each thread has its
  // own).
  static thread_local std::vector<BondEnergy> scratch;
  scratch.assign(ThreadCount(), BondEnergy{});
  std::vector<BondEnergy>& sums = scratch;
  // A plain branch rather than an OpenMP `if` clause, which still costs a futex call per step.
  if (bonds < ParallelThreshold && elements < ParallelThreshold) {
    EvaluateBlock(domain, passes, options, 0, bonds, sums[0]);
    for (long i = 0; i < elements; ++i) GatherOne(adj, b, e, i);
  } else {
    // One parallel region for the whole update: bonds in static blocks, then (after the
    // barrier every response is written) elements.
#pragma omp parallel
    {
      int threads = 1;
#ifdef _OPENMP
      threads = omp_get_num_threads();
#endif
      const int id = ThreadId();
      const long chunk = (bonds + threads - 1) / threads;
      const long begin = std::min(bonds, id * chunk), end = std::min(bonds, begin + chunk);
      EvaluateBlock(domain, passes, options, begin, end, sums[id]);
#pragma omp barrier
#pragma omp for schedule(static)
      for (long i = 0; i < elements; ++i) GatherOne(adj, b, e, i);
    }
  }
  if (options.computeEnergy) StoreEnergy(domain, sums);
}

} // namespace DEM
