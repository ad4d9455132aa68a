#include "GranOO/DEM/TensionSpecimen.hpp"

#include "GranOO/DEM/EquivalentCylinder.hpp"
#include "GranOO/Util/Error.hpp"

#include <cmath>

namespace DEM {

namespace {

const char* const BoxSets[2][2] = {{"yMin", "yMax"}, {"zMin", "zMax"}};

bool HasBoxSets(const DiscreteDomain& d) {
  for (const auto& pair : BoxSets)
    for (const char* set : pair)
      if (!d.HasElementSet(set) || d.GetElementSet(set).Empty()) return false;
  return true;
}

double Mean(const std::vector<double>& coordinate, const ElementSet& set) {
  double sum = 0.;
  for (std::uint32_t i : set) sum += coordinate[i];
  return sum / static_cast<double>(set.Size());
}

} // namespace

TensionSpecimen TensionSpecimen::Compute(const DiscreteDomain& d, const std::string& minSet,
                                         const std::string& maxSet,
                                         const std::string& radiusSet, bool useInitial) {
  TensionSpecimen s;
  if (d.HasElementSet(radiusSet) || !HasBoxSets(d)) { // the error names the lateral set
    const EquivalentCylinder c = EquivalentCylinder::Compute(d, minSet, maxSet, radiusSet,
                                                             useInitial);
    s.length = c.length;
    s.lateral = Eigen::Vector2d::Constant(2. * c.radius);
    s.area = M_PI * c.radius * c.radius; // S0 of eq 3.11
    s.axisOrigin = c.axisOrigin;
    return s;
  }
  s.shape = Shape::Box;
  const ElementArrays& e = d.Elements();
  const Vec3Array& p = useInitial ? e.initialPosition : e.position;
  double radius = 0.;
  for (double r : e.radius) radius += r;
  radius /= static_cast<double>(e.Size());
  const ElementSet& xMin = d.GetElementSet(minSet);
  const ElementSet& xMax = d.GetElementSet(maxSet);
  if (xMin.Empty() || xMax.Empty())
    throw Util::Error("the tension specimen needs non-empty sets '" + minSet + "' and '" + maxSet +
                          "'",
                      {}, "check the face sets of the sample (granoo info FILE.gdd lists them)");
  const double x0 = Mean(p.x, xMin);
  s.length = Mean(p.x, xMax) - x0 + 2. * radius; // thesis eq 3.8
  const std::vector<double>* axes[2] = {&p.y, &p.z};
  for (int a = 0; a < 2; ++a) {
    const double lo = Mean(*axes[a], d.GetElementSet(BoxSets[a][0]));
    const double hi = Mean(*axes[a], d.GetElementSet(BoxSets[a][1]));
    s.lateral[a] = hi - lo + 2. * radius; // eq 3.8 along y and z
    s.axisOrigin[a + 1] = 0.5 * (lo + hi);
  }
  s.axisOrigin.x() = x0 - radius;
  s.area = s.lateral.prod();
  return s;
}

} // namespace DEM
