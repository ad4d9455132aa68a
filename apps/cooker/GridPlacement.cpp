#include "GridPlacement.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>

namespace {

struct Site {
  double x, y, z;
};

// How many sites `spacing` apart fit along an edge, at least `margin` from its walls; along a
// periodic axis there are no walls, and the first and last sites are at least `spacing` apart
// across the face. (shift: the rows' offset, below.)
long SitesAlong(double edge, bool periodic, double spacing, double margin, double shift) {
  if (periodic) return static_cast<long>(std::floor(edge / spacing - 2. * shift));
  const double room = edge - 2. * margin;
  return room < 0. ? 0 : static_cast<long>(std::floor(room / spacing - 2. * shift)) + 1;
}

// Grid sites of a cross-section (y, z) of the container, at least `margin` from its lateral
// walls, in row order.
// `shift` (0 or 1/2) offsets the rows by that fraction of the spacing (the centred layers of a
// body-centred grid).
std::vector<Site> Section(const Container& c, double spacing, double margin, double shift = 0.) {
  std::vector<Site> sites;
  if (c.kind == Container::Kind::Cylinder) {
    const double limit = c.radius - margin;
    if (limit < 0.) return sites;
    const long half = static_cast<long>(std::floor(limit / spacing)) + 1;
    for (long k = -half; k <= half; ++k)
      for (long j = -half; j <= half; ++j) {
        const double y = (j + shift) * spacing, z = (k + shift) * spacing;
        if (std::hypot(y, z) <= limit) sites.push_back({0., y, z});
      }
  } else {
    const long ny = SitesAlong(c.yHi - c.yLo, c.periodic[1], spacing, margin, shift);
    const long nz = SitesAlong(c.zHi - c.zLo, c.periodic[2], spacing, margin, shift);
    if (ny < 1 || nz < 1) return sites;
    const double y0 = 0.5 * (c.yLo + c.yHi) - 0.5 * (ny - 1) * spacing;
    const double z0 = 0.5 * (c.zLo + c.zHi) - 0.5 * (nz - 1) * spacing;
    for (long k = 0; k < nz; ++k)
      for (long j = 0; j < ny; ++j) sites.push_back({0., y0 + j * spacing, z0 + k * spacing});
  }
  return sites;
}

void Place(Packing& p, std::size_t i, const Site& s, double radius, double speed, Random& random) {
  p.x[i] = s.x, p.y[i] = s.y, p.z[i] = s.z;
  p.baseRadius[i] = p.radius[i] = radius;
  // a random direction (uniform on the sphere) times the speed
  const double u = random.Uniform(-1., 1.), phi = random.Uniform(0., 2. * M_PI);
  const double w = std::sqrt(std::max(0., 1. - u * u));
  p.vx[i] = speed * u, p.vy[i] = speed * w * std::cos(phi), p.vz[i] = speed * w * std::sin(phi);
}

} // namespace

std::vector<double> GridPlacement::DrawRadii(std::size_t n, double chi, Random& random) {
  std::vector<double> radii(n);
  for (auto& r : radii) r = 1. + chi * (random.Uniform() - 0.5); // thesis eq 3.6, uniform law
  return radii;
}

void GridPlacement::SetMasses(Packing& p) {
  for (std::size_t i = 0; i < p.Size(); ++i) {
    const double r = p.baseRadius[i];
    p.mass[i] = r * r * r;
    p.inverseMass[i] = 1. / p.mass[i];
  }
}

double GridPlacement::Column(Packing& p, const Container& c, const std::vector<double>& radii,
                             double spacing, double speed, Random& random) {
  // Body-centred layers: square rows of spacing a, every other layer shifted by a/2 in y and z,
  // layers a/2 apart; nearest neighbours sqrt(3) a / 2 = `spacing` apart.
  const double a = 2. * spacing / std::sqrt(3.);
  const double rMax = *std::max_element(radii.begin(), radii.end());
  const std::vector<Site> layer[2] = {Section(c, a, rMax, 0.), Section(c, a, rMax, 0.5)};
  if (layer[0].empty() || layer[1].empty())
    throw Util::Error("the container's cross-section holds no grid site");
  p.Resize(radii.size());
  double top = c.xLo;
  std::size_t i = 0;
  for (long l = 0; i < radii.size(); ++l) {
    const double x = c.xLo + rMax + 0.5 * a * static_cast<double>(l);
    for (Site s : layer[l % 2]) {
      if (i == radii.size()) break;
      s.x = x;
      Place(p, i, s, radii[i], speed, random);
      top = std::max(top, x + rMax);
      ++i;
    }
  }
  SetMasses(p);
  return top;
}

double GridPlacement::Fill(Packing& p, const Container& c, const std::vector<double>& radii,
                           double speed, Random& random) {
  const double rMax = *std::max_element(radii.begin(), radii.end());
  const std::size_t n = radii.size();
  auto sites = [&](double spacing) {
    std::vector<Site> all;
    const long layers = SitesAlong(c.xHi - c.xLo, c.periodic[0], spacing, rMax, 0.);
    if (layers < 1) return all;
    const double x0 = 0.5 * (c.xLo + c.xHi) - 0.5 * (layers - 1) * spacing;
    const std::vector<Site> section = Section(c, spacing, rMax);
    for (long l = 0; l < layers; ++l)
      for (Site s : section) {
        s.x = x0 + l * spacing;
        all.push_back(s);
      }
    return all;
  };
  // Bisection on the spacing: the largest one holding n sites.
  const double typical = std::cbrt(c.Volume() / static_cast<double>(n));
  double lo = 0.25 * typical, hi = 2. * typical; // at most ~64 n sites
  if (sites(lo).size() < n) throw Util::Error("the container cannot hold the elements");
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sites(mid).size() >= n ? lo : hi) = mid;
  }
  std::vector<Site> all = sites(lo);
  // n sites drawn without replacement (partial Fisher-Yates), then kept in grid order.
  std::vector<std::size_t> index(all.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  for (std::size_t i = 0; i < n; ++i) std::swap(index[i], index[i + random.Below(index.size() - i)]);
  std::sort(index.begin(), index.begin() + static_cast<long>(n));
  p.Resize(n);
  for (std::size_t i = 0; i < n; ++i) Place(p, i, all[index[i]], radii[i], speed, random);
  SetMasses(p);
  return lo;
}
