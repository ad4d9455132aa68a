#include "GranOO/DEM/GaugeSection.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace DEM {

namespace {

double MeanRadius(const ElementArrays& e) {
  double sum = 0.;
  for (double r : e.radius) sum += r;
  return sum / static_cast<double>(e.Size());
}

void RequireElements(std::size_t count, const std::string& what) {
  if (count < 3)
    throw Util::Error("the gauge section's " + what + " holds " + std::to_string(count) +
                          " elements, too few to measure a strain",
                      {}, "a gauge section needs a sample of several element diameters along X; "
                          "widen the slabs (slab thickness) or use a longer sample");
}

// Mean reference abscissa and mean X displacement of the elements whose reference abscissa
// is within `half` of xc.
struct Slab {
  double x0 = 0., ux = 0.;
  std::size_t count = 0;
};
Slab SlabAt(const ElementArrays& e, double xc, double half) {
  Slab s;
  for (std::uint32_t i = 0; i < e.Size(); ++i) {
    const double x0 = e.initialPosition.x[i];
    if (e.IsPlane(i) || std::abs(x0 - xc) > half) continue;
    s.x0 += x0;
    s.ux += e.position.x[i] - x0;
    ++s.count;
  }
  if (s.count > 0) s.x0 /= static_cast<double>(s.count), s.ux /= static_cast<double>(s.count);
  return s;
}

// Sums of one slice of the lateral gauge: reference centroid, mean transverse displacement,
// and the moments of the least-squares fit.
struct Slice {
  double y0 = 0., z0 = 0., uy = 0., uz = 0., yy = 0., zz = 0., yu = 0., zu = 0.;
  double count = 0.;
  void Add(double y, double z, double dy, double dz) {
    y0 += y, z0 += z, uy += dy, uz += dz;
    yy += y * y, zz += z * z, yu += y * dy, zu += z * dz;
    ++count;
  }
  // sum over the slice of rho0 . du and |rho0|^2 about its centroid and mean displacement.
  double Correlation() const { return yu + zu - (y0 * uy + z0 * uz) / count; }
  double Spread() const { return yy + zz - (y0 * y0 + z0 * z0) / count; }
};

} // namespace

GaugeSection GaugeSection::Measure(const DiscreteDomain& domain,
                                   const TensionSpecimen& initial, const Options& options) {
  const ElementArrays& e = domain.Elements();
  const double thickness = options.slabThickness * 2. * MeanRadius(e);
  const double xc = initial.Middle();
  const double offset = 0.5 * options.gaugeFraction * initial.length;
  GaugeSection g;
  const Slab lower = SlabAt(e, xc - offset, 0.5 * thickness);
  const Slab upper = SlabAt(e, xc + offset, 0.5 * thickness);
  g.slabElements[0] = lower.count, g.slabElements[1] = upper.count;
  RequireElements(lower.count, "lower extensometer slab");
  RequireElements(upper.count, "upper extensometer slab");
  g.gaugeLength = upper.x0 - lower.x0;
  g.axialStrain = (upper.ux - lower.ux) / g.gaugeLength;

  const double half = 0.5 * options.lateralFraction * initial.length;
  const auto slices = static_cast<std::size_t>(std::ceil(2. * half / thickness));
  std::vector<Slice> slice(std::max<std::size_t>(slices, 1));
  const Eigen::Vector3d& axis = initial.axisOrigin;
  for (std::uint32_t i = 0; i < e.Size(); ++i) {
    const double x0 = e.initialPosition.x[i];
    if (e.IsPlane(i) || std::abs(x0 - xc) > half) continue;
    const auto k = std::min(slice.size() - 1,
                            static_cast<std::size_t>((x0 - (xc - half)) / thickness));
    const double y0 = e.initialPosition.y[i], z0 = e.initialPosition.z[i];
    // About the cylinder's axis: the sums then cancel no digits wherever the sample lies.
    slice[k].Add(y0 - axis.y(), z0 - axis.z(), e.position.y[i] - y0, e.position.z[i] - z0);
    ++g.lateralElements;
  }
  RequireElements(g.lateralElements, "lateral gauge");
  double correlation = 0., spread = 0.;
  for (const Slice& s : slice)
    if (s.count > 1.) correlation += s.Correlation(), spread += s.Spread();
  g.lateralStrain = correlation / spread;
  return g;
}

} // namespace DEM
