#include "GranOO/DEM/SampleMetrics.hpp"

#include "GranOO/DEM/EquivalentCylinder.hpp"
#include "GranOO/DEM/FabricAnisotropy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace DEM {

namespace {

// Gauss-Legendre rule of order 12 on [-1, 1], nodes from Newton's iteration on P_12.
struct GaussLegendre {
  static constexpr int Order = 12;
  std::array<double, Order> node{}, weight{};
  GaussLegendre() {
    for (int i = 0; i < Order; ++i) {
      double x = std::cos(M_PI * (i + 0.75) / (Order + 0.5)), dp = 1.;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1., p1 = x;
        for (int k = 2; k <= Order; ++k) {
          const double p2 = ((2. * k - 1.) * x * p1 - (k - 1.) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = Order * (x * p1 - p0) / (x * x - 1.);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      node[i] = x;
      weight[i] = 2. / ((1. - x * x) * dp * dp);
    }
  }
  // Integral of f over [a, b], split at the sorted `breaks` inside it (where f has kinks).
  template <class F> double Integrate(double a, double b, std::vector<double> breaks, F&& f) const {
    if (!(b > a)) return 0.;
    breaks.push_back(a);
    breaks.push_back(b);
    std::sort(breaks.begin(), breaks.end());
    double sum = 0.;
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
      const double lo = std::max(a, breaks[k]), hi = std::min(b, breaks[k + 1]);
      if (!(hi > lo)) continue;
      const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
      for (int i = 0; i < Order; ++i) sum += weight[i] * half * f(mid + half * node[i]);
    }
    return sum;
  }
};

const GaussLegendre& Rule() {
  static const GaussLegendre rule;
  return rule;
}

// Area of the intersection of two discs of radii a and b whose centres are d apart.
double LensArea(double a, double b, double d) {
  if (a <= 0. || b <= 0. || d >= a + b) return 0.;
  if (d <= std::abs(a - b)) return M_PI * std::min(a, b) * std::min(a, b);
  const double ca = std::clamp((d * d + a * a - b * b) / (2. * d * a), -1., 1.);
  const double cb = std::clamp((d * d + b * b - a * a) / (2. * d * b), -1., 1.);
  const double k = (-d + a + b) * (d + a - b) * (d - a + b) * (d + a + b);
  return a * a * std::acos(ca) + b * b * std::acos(cb) - 0.5 * std::sqrt(std::max(k, 0.));
}

// Angles theta in (-pi/2, pi/2) where the slice radius rho = r cos(theta) equals `value`.
void AddBreaks(std::vector<double>& breaks, double value, double r) {
  if (value > 0. && value < r) {
    const double t = std::acos(value / r);
    breaks.push_back(-t);
    breaks.push_back(t);
  }
}

// The parameter theta of a sphere slice at coordinate c + r sin(theta), clamped.
double AngleOf(double coordinate, double centre, double r) {
  return std::asin(std::clamp((coordinate - centre) / r, -1., 1.));
}

// Area of the disc of radius rho centred at (yc, zc) inside the rectangle [lo, hi] (y, z).
double DiscInRectangle(double rho, double yc, double zc, double y0, double y1, double z0,
                       double z1) {
  if (rho <= 0.) return 0.;
  // Chords at y = yc + rho sin(phi), dy = rho cos(phi) dphi; kinks where the chord's half
  // length rho cos(phi) reaches the z edges.
  std::vector<double> breaks;
  AddBreaks(breaks, std::abs(z0 - zc), rho);
  AddBreaks(breaks, std::abs(z1 - zc), rho);
  return Rule().Integrate(AngleOf(y0, yc, rho), AngleOf(y1, yc, rho), breaks, [&](double phi) {
    const double h = rho * std::cos(phi);
    const double chord = std::max(0., std::min(zc + h, z1) - std::max(zc - h, z0));
    return chord * h;
  });
}

} // namespace

const char* SampleMetrics::ShapeName(Shape shape) {
  switch (shape) {
  case Shape::Cylinder: return "cylinder";
  case Shape::Box: return "box";
  default: return "none";
  }
}

double SampleMetrics::SphereInCylinder(const Eigen::Vector3d& c, double r, double x0, double x1,
                                       double yc, double zc, double rc) {
  if (!(x1 > x0) || !(rc > 0.)) return 0.;
  const double d = std::hypot(c.y() - yc, c.z() - zc);
  if (c.x() + r <= x0 || c.x() - r >= x1 || d - r >= rc) return 0.;
  if (c.x() - r >= x0 && c.x() + r <= x1 && d + r <= rc) return 4. / 3. * M_PI * r * r * r;
  // Slices x = c.x + r sin(theta) of radius rho = r cos(theta), dx = r cos(theta) dtheta; the
  // lens area has kinks where rho = |rc - d| and rho = rc + d.
  std::vector<double> breaks;
  AddBreaks(breaks, std::abs(rc - d), r);
  AddBreaks(breaks, rc + d, r);
  return Rule().Integrate(AngleOf(x0, c.x(), r), AngleOf(x1, c.x(), r), breaks, [&](double t) {
    const double rho = r * std::cos(t);
    return LensArea(rho, rc, d) * rho;
  });
}

double SampleMetrics::SphereInBox(const Eigen::Vector3d& c, double r, const Eigen::Vector3d& lo,
                                  const Eigen::Vector3d& hi) {
  if (((hi - lo).array() <= 0.).any()) return 0.;
  if (((c.array() + r) <= lo.array()).any() || ((c.array() - r) >= hi.array()).any()) return 0.;
  if (((c.array() - r) >= lo.array()).all() && ((c.array() + r) <= hi.array()).all())
    return 4. / 3. * M_PI * r * r * r;
  // Slices along x; kinks where the slice disc reaches an edge line or a corner of the
  // rectangle [lo, hi] in (y, z).
  std::vector<double> breaks;
  for (double y : {lo.y(), hi.y()}) {
    AddBreaks(breaks, std::abs(y - c.y()), r);
    for (double z : {lo.z(), hi.z()}) AddBreaks(breaks, std::hypot(y - c.y(), z - c.z()), r);
  }
  for (double z : {lo.z(), hi.z()}) AddBreaks(breaks, std::abs(z - c.z()), r);
  return Rule().Integrate(AngleOf(lo.x(), c.x(), r), AngleOf(hi.x(), c.x(), r), breaks,
                          [&](double t) {
                            const double rho = r * std::cos(t);
                            return DiscInRectangle(rho, c.y(), c.z(), lo.y(), hi.y(), lo.z(),
                                                   hi.z()) *
                                   rho;
                          });
}

namespace {

// A box sample: both face sets of every aperiodic axis (a periodic axis has none).
template <class Has> bool BoxFaces(const DiscreteDomain& domain, const Has& has) {
  const char* names[3][2] = {{"xMin", "xMax"}, {"yMin", "yMax"}, {"zMin", "zMax"}};
  for (int a = 0; a < 3; ++a)
    if (!domain.Periodicity().periodic[a] && !(has(names[a][0]) && has(names[a][1])))
      return false;
  return true;
}

} // namespace

SampleMetrics SampleMetrics::Compute(const DiscreteDomain& domain) {
  SampleMetrics m;
  const ElementArrays& e = domain.Elements();
  const std::size_t n = e.Size();
  m.radiusMin = std::numeric_limits<double>::infinity();
  m.radiusMax = -m.radiusMin;
  double radiusSum = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    if (e.shape[i] != ElementShape::Sphere) continue;
    const double r = e.radius[i];
    ++m.elements;
    radiusSum += r;
    m.radiusMin = std::min(m.radiusMin, r);
    m.radiusMax = std::max(m.radiusMax, r);
    m.sphereVolume += 4. / 3. * M_PI * r * r * r;
  }
  if (m.elements == 0) {
    m.radiusMin = m.radiusMax = 0.;
    return m;
  }
  m.radiusMean = radiusSum / static_cast<double>(m.elements);
  m.dispersion = (m.radiusMax - m.radiusMin) / m.radiusMean; // thesis eq 3.6

  // Bonds and their directions.
  const BondArrays& b = domain.Bonds();
  FabricAnisotropy fabric;
  for (std::size_t k = 0; k < b.Size(); ++k) {
    const std::uint32_t i = b.first[k], j = b.second[k];
    if (b.broken[k] || e.shape[i] != ElementShape::Sphere || e.shape[j] != ElementShape::Sphere)
      continue;
    ++m.bonds;
    const Eigen::Vector3d d = e.Separation(i, j);
    if (d.squaredNorm() > 0.) fabric.Add(d);
  }
  m.coordination = 2. * static_cast<double>(m.bonds) / static_cast<double>(m.elements);
  m.anisotropyContacts = fabric.ContactCount();
  m.anisotropy = fabric.Value();
  m.anisotropyNoise = m.anisotropyContacts ? fabric.Noise() : 0.;

  // Equivalent shape from the face sets.
  auto has = [&](const char* id) {
    return domain.HasElementSet(id) && !domain.GetElementSet(id).Empty();
  };
  auto mean = [&](const char* id, int axis) {
    const ElementSet set = domain.GetElementSet(id);
    const std::vector<double>& c = axis == 0 ? e.position.x : axis == 1 ? e.position.y : e.position.z;
    double sum = 0.;
    for (std::uint32_t i : set) sum += c[i];
    return sum / static_cast<double>(set.Size());
  };
  const double margin = 4. * m.radiusMean; // two mean diameters
  m.interiorMargin = margin;
  if (has("xMin") && has("xMax") && has("radius")) {
    m.shape = Shape::Cylinder;
    const EquivalentCylinder c = EquivalentCylinder::Compute(domain, "xMin", "xMax", "radius", false);
    m.origin = c.axisOrigin;
    m.length = c.length;
    m.radius = c.radius;
    m.size = Eigen::Vector3d(c.length, 2. * c.radius, 2. * c.radius);
    m.volume = c.volume;
    const double x0 = c.axisOrigin.x() + margin, x1 = c.axisOrigin.x() + c.length - margin;
    const double rc = c.radius - margin;
    if (x1 > x0 && rc > 0.) {
      m.interiorVolume = M_PI * rc * rc * (x1 - x0);
      double inside = 0.;
      for (std::size_t i = 0; i < n; ++i)
        if (e.shape[i] == ElementShape::Sphere)
          inside += SphereInCylinder(e.position.Get(i), e.radius[i], x0, x1, c.axisOrigin.y(),
                                     c.axisOrigin.z(), rc);
      m.interiorVolumeFraction = inside / m.interiorVolume;
    }
  } else if (BoxFaces(domain, has)) {
    m.shape = Shape::Box;
    const PeriodicBox& cell = e.periodicity;
    const char* names[3][2] = {{"xMin", "xMax"}, {"yMin", "yMax"}, {"zMin", "zMax"}};
    for (int a = 0; a < 3; ++a) {
      if (cell.periodic[a]) { // the period, and no wall layer across it
        m.origin[a] = cell.lower[a];
        m.size[a] = cell.length[a];
        continue;
      }
      const double lo = mean(names[a][0], a), hi = mean(names[a][1], a);
      m.origin[a] = lo - m.radiusMean;
      // Eq 3.8 along each axis (GAP-9: docs/decisions.md, Sample construction).
      m.size[a] = hi - lo + 2. * m.radiusMean;
    }
    m.volume = m.size.prod();
    Eigen::Vector3d lo = m.origin.array() + margin;
    Eigen::Vector3d hi = (m.origin + m.size).array() - margin;
    for (int a = 0; a < 3; ++a)
      if (cell.periodic[a]) lo[a] = m.origin[a], hi[a] = m.origin[a] + m.size[a];
    if (((hi - lo).array() > 0.).all()) {
      m.interiorVolume = (hi - lo).prod();
      // Along a periodic axis a sphere counts whole: the parts beyond the cell are its images.
      for (int a = 0; a < 3; ++a)
        if (cell.periodic[a]) lo[a] -= m.radiusMax, hi[a] += m.radiusMax;
      double inside = 0.;
      for (std::size_t i = 0; i < n; ++i)
        if (e.shape[i] == ElementShape::Sphere)
          inside += SphereInBox(e.position.Get(i), e.radius[i], lo, hi);
      m.interiorVolumeFraction = inside / m.interiorVolume;
    }
  }
  if (m.volume > 0.) m.volumeFraction = m.sphereVolume / m.volume;
  return m;
}

} // namespace DEM
