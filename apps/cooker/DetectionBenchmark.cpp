#include "DetectionBenchmark.hpp"

#include "CompactionEngine.hpp"
#include "GridPlacement.hpp"
#include "Random.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// n elements on a jittered FCC lattice (nearest distance 2.11: f ~ 0.64 for chi = 0.25) in a
// cube, and the box around it.
void Lattice(long n, Packing& p, Container& c, Random& random) {
  const double a = 2.11 * std::sqrt(2.); // cubic cell edge
  const long cells = static_cast<long>(std::ceil(std::cbrt(n / 4.)));
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const std::vector<double> radii = GridPlacement::DrawRadii(static_cast<std::size_t>(n), 0.25, random);
  p.Resize(static_cast<std::size_t>(n));
  long i = 0;
  for (long k = 0; k < cells && i < n; ++k)
    for (long j = 0; j < cells && i < n; ++j)
      for (long l = 0; l < cells && i < n; ++l)
        for (int b = 0; b < 4 && i < n; ++b, ++i) {
          p.x[i] = a * (l + basis[b][0]) + random.Uniform(-0.05, 0.05);
          p.y[i] = a * (j + basis[b][1]) + random.Uniform(-0.05, 0.05);
          p.z[i] = a * (k + basis[b][2]) + random.Uniform(-0.05, 0.05);
          p.baseRadius[i] = p.radius[i] = radii[i];
          p.vx[i] = random.Uniform(-0.01, 0.01);
          p.vy[i] = random.Uniform(-0.01, 0.01);
          p.vz[i] = random.Uniform(-0.01, 0.01);
        }
  GridPlacement::SetMasses(p);
  c.kind = Container::Kind::Box;
  c.xLo = c.yLo = c.zLo = -1.2;
  c.xHi = c.yHi = c.zHi = a * cells + 1.2;
}

} // namespace

std::vector<DetectionBenchmark::Row> DetectionBenchmark::Run(const std::vector<long>& counts,
                                                             int steps, int repeats) {
  std::vector<Row> rows;
  for (long n : counts) {
    Random random(12345);
    Packing p;
    Container c;
    Lattice(n, p, c, random);
    Row row;
    row.elements = n;
    NeighbourList list;
    list.Build(p.x, p.y, p.z, p.radius, 0.3); // sizes the buffers
    row.buildSeconds = 1e300;
    for (int r = 0; r < repeats; ++r) {
      const double t = Now();
      list.Build(p.x, p.y, p.z, p.radius, 0.3);
      row.buildSeconds = std::min(row.buildSeconds, Now() - t);
    }
    row.pairs = static_cast<double>(list.Pairs()) / static_cast<double>(n);

    CompactionEngine::Parameters parameters;
    CompactionEngine engine(p, c, parameters);
    engine.SetDrag(0.05);
    engine.Step(); // first build
    row.stepSeconds = 1e300;
    for (int r = 0; r < repeats; ++r) {
      const double detection0 = engine.DetectionSeconds(), force0 = engine.ForceSeconds();
      const long builds0 = engine.Neighbours().Builds();
      for (int s = 0; s < steps; ++s) engine.Step();
      const double force = (engine.ForceSeconds() - force0) / steps;
      if (force < row.stepSeconds) {
        row.stepSeconds = force;
        row.builds = engine.Neighbours().Builds() - builds0;
        row.steps = steps;
        row.detectionPerStep = (engine.DetectionSeconds() - detection0) / steps;
      }
    }
    rows.push_back(row);
  }
  return rows;
}
