// Contact detection and the normal contact laws (DEM::ContactUpdate): ns per particle-step on
// a random cloud of N spheres whose mean number of overlapping neighbours is about 5.2, at
// rest (the Verlet list is built once) and drifting (rebuilt as the skin is used up), with
// equal spheres and with 5 % of them three times larger. A data point for the granular scene;
// the full scene through the plugins is granoo-bench's job.
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace {

// N spheres in a unit cube; radius r such that the expected number of centres within 2r of a
// centre (Poisson) is 5.2: N (4/3) pi (2r)^3 = 5.2.
DEM::DiscreteDomain Cloud(int n, bool someLarge) {
  const double r = std::cbrt(5.2 / (n * 32. / 3. * M_PI));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0., 1.);
  DEM::DiscreteDomain d;
  for (int i = 0; i < n; ++i)
    d.AddSphere({u(rng), u(rng), u(rng)}, (someLarge && i % 20 == 0 ? 3. : 1.) * r, 2500.);
  return d;
}

void Contacts(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool large = state.range(1) != 0, drifting = state.range(2) != 0;
  DEM::DiscreteDomain d = Cloud(n, large);
  std::mt19937 rng(12);
  std::normal_distribution<double> g(0., 1.);
  const double r = d.Elements().radius[1];
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    d.Elements().velocity.Set(i, 1e-3 * r * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  DEM::ContactUpdate update("Hertz", {70e9, 0.2}, {0.1});
  for (auto _ : state) {
    if (drifting) // 1e-3 r per step: about 50 steps per rebuild with the default skin
      for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
        d.Elements().position.Add(i, d.Elements().velocity.Get(i));
    update.Apply(d);
    benchmark::DoNotOptimize(d.Elements().force.x.data());
  }
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * n,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts_per_particle"] = 2. * d.ContactCount() / n;
  state.counters["rebuilds"] = static_cast<double>(update.Rebuilds());
}

} // namespace

// (N, 5 % three times larger, drifting)
BENCHMARK(Contacts)
    ->Args({10000, 0, 0})
    ->Args({10000, 0, 1})
    ->Args({10000, 1, 1})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
