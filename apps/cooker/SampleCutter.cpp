#include "SampleCutter.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

double SampleCutter::Depth(const Container& t, double x, double y, double z) {
  double d = std::min(x - t.xLo, t.xHi - x);
  if (t.kind == Container::Kind::Cylinder)
    return std::min(d, t.radius - std::hypot(y, z));
  return std::min({d, y - t.yLo, t.yHi - y, z - t.zLo, t.zHi - z});
}

SampleCutter::Result SampleCutter::Run(Packing& p, const Container& t, std::size_t count,
                                       double depth) {
  const std::size_t n = p.Size();
  if (n < count)
    throw Util::Error("the compacted packing holds fewer elements than asked for");
  const double xc = 0.5 * (t.xLo + t.xHi);
  const double yc = t.kind == Container::Kind::Box ? 0.5 * (t.yLo + t.yHi) : 0.;
  const double zc = t.kind == Container::Kind::Box ? 0.5 * (t.zLo + t.zHi) : 0.;
  std::vector<double> d(n);
  std::vector<std::size_t> order(n);
  // Depths at scale q, and the count-th deepest minus the required depth: decreasing in q (a
  // larger scale pushes the elements out of the fixed target).
  auto excess = [&](double q, bool keepOrder) {
    for (std::size_t i = 0; i < n; ++i)
      d[i] = Depth(t, xc + q * (p.x[i] - xc), yc + q * (p.y[i] - yc), zc + q * (p.z[i] - zc));
    std::iota(order.begin(), order.end(), 0);
    auto deeper = [&](std::size_t a, std::size_t b) { return d[a] > d[b] || (d[a] == d[b] && a < b); };
    if (keepOrder) std::sort(order.begin(), order.end(), deeper);
    else std::nth_element(order.begin(), order.begin() + static_cast<long>(count) - 1, order.end(), deeper);
    double rSum = 0.;
    if (keepOrder)
      for (std::size_t k = 0; k < count; ++k) rSum += p.radius[order[k]];
    const double rMean = keepOrder ? q * rSum / static_cast<double>(count) : q;
    return d[order[count - 1]] - depth * rMean;
  };
  // The mean radius of the packing is ~1 (reduced units): bracket q, then bisect.
  double lo = 0.8, hi = 1.25;
  if (excess(lo, true) < 0. || excess(hi, true) > 0.)
    throw Util::Error("cannot cut the target shape out of the compacted packing (depth excess " +
                      std::to_string(excess(lo, true)) + " at scale " + std::to_string(lo) + ", " +
                      std::to_string(excess(hi, true)) + " at " + std::to_string(hi) + ", " +
                      std::to_string(n) + " elements for " + std::to_string(count) + ")");
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid, true) >= 0. ? lo : hi) = mid;
  }
  const double q = lo; // the count-th deepest lies at least `depth` mean radii deep
  excess(q, true);
  std::vector<std::size_t> keep(order.begin(), order.begin() + static_cast<long>(count));
  std::sort(keep.begin(), keep.end());
  Packing out;
  out.Resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = keep[k];
    out.x[k] = xc + q * (p.x[i] - xc), out.y[k] = yc + q * (p.y[i] - yc), out.z[k] = zc + q * (p.z[i] - zc);
    out.baseRadius[k] = p.baseRadius[i];
    out.radius[k] = q * p.radius[i];
    out.mass[k] = p.mass[i], out.inverseMass[k] = p.inverseMass[i];
  }
  Result r;
  r.scale = q;
  r.dropped = n - count;
  p = std::move(out);
  return r;
}
