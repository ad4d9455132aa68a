// Cooked samples meet the acceptance criteria of thesis §3.3 (the targets of the cooker's issue)
// at a size suited to CI: N = 3000 elements in a cube (10 mm) and in a cylinder of length twice
// its diameter (L = 10 mm, R = 2.5 mm), both methods, chi = 0.25:
//   coordination 5.9 - 6.5, interior volume fraction 0.62 - 0.66, e / e_noise < 5,
//   the equivalent shape within 2% of the target;
// and chi = 0 gives a far higher anisotropy with the default (dynamic) method. No face set holds
// an unbonded element (a load on it would pull a loose grain, not the material).
#include "CompactionCooker.hpp"

#include "GranOO/DEM/SampleMetrics.hpp"

#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <map>
#include <string>
#include <tuple>

namespace {

constexpr long CiCount = 3000;

CookOptions Options(Container::Kind shape, CookOptions::Method method, double chi) {
  CookOptions o;
  o.shape = shape;
  if (shape == Container::Kind::Cylinder) o.length = 0.01, o.radius = 0.0025;
  else o.size = Eigen::Vector3d(0.01, 0.01, 0.01);
  o.count = CiCount;
  o.dispersion = chi;
  o.method = method;
  o.seed = 1;
  return o;
}

struct CookedFigures {
  DEM::SampleMetrics metrics;
  bool stable = false;
  std::size_t unbondedOnFaces = 0; // face-set elements without a bond
};

std::size_t UnbondedOnFaces(const DEM::DiscreteDomain& d) {
  std::vector<int> bonds(d.ElementCount(), 0);
  for (std::size_t b = 0; b < d.BondCount(); ++b) ++bonds[d.Bonds().first[b]], ++bonds[d.Bonds().second[b]];
  std::size_t count = 0;
  for (const char* id : {"xMin", "xMax", "radius", "yMin", "yMax", "zMin", "zMax"})
    if (d.HasElementSet(id))
      for (std::uint32_t i : d.GetElementSet(id)) count += bonds[i] == 0;
  return count;
}

// Cooked once per configuration and shared by the tests.
const DEM::SampleMetrics& Cooked(Container::Kind shape, CookOptions::Method method, double chi,
                                 bool* stable = nullptr, std::size_t* unbondedOnFaces = nullptr) {
  static std::map<std::tuple<int, int, double>, CookedFigures> cache;
  const auto key = std::make_tuple(static_cast<int>(shape), static_cast<int>(method), chi);
  auto it = cache.find(key);
  if (it == cache.end()) {
#ifdef _OPENMP
    omp_set_dynamic(1); // as the cooker does: no more threads than idle cores
#endif
    const CompactionCooker::Result r = CompactionCooker::Cook(Options(shape, method, chi));
    it = cache.emplace(key, CookedFigures{DEM::SampleMetrics::Compute(r.domain), r.outcome.stable,
                                          UnbondedOnFaces(r.domain)})
             .first;
  }
  if (stable) *stable = it->second.stable;
  if (unbondedOnFaces) *unbondedOnFaces = it->second.unbondedOnFaces;
  return it->second.metrics;
}

struct Case {
  Container::Kind shape;
  CookOptions::Method method;
  const char* name;
};

class CookedSample : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(CookedSample, MeetsTheAcceptanceCriteria) {
  const Case c = GetParam();
  bool stable = false;
  std::size_t unbondedOnFaces = 1;
  const DEM::SampleMetrics& m = Cooked(c.shape, c.method, 0.25, &stable, &unbondedOnFaces);
  EXPECT_TRUE(stable);
  EXPECT_EQ(unbondedOnFaces, 0u) << "a face set holds elements without a bond";
  EXPECT_EQ(m.elements, static_cast<std::size_t>(CiCount));
  EXPECT_GE(m.coordination, 5.9);
  EXPECT_LE(m.coordination, 6.5);
  EXPECT_GE(m.interiorVolumeFraction, 0.62);
  EXPECT_LE(m.interiorVolumeFraction, 0.66);
  EXPECT_LT(m.anisotropy / m.anisotropyNoise, 5.);
  EXPECT_NEAR(m.dispersion, 0.25, 0.01);
  // fills the target shape
  if (c.shape == Container::Kind::Cylinder) {
    ASSERT_EQ(m.shape, DEM::SampleMetrics::Shape::Cylinder);
    EXPECT_NEAR(m.length / 0.01, 1., 0.02);
    EXPECT_NEAR(m.radius / 0.0025, 1., 0.02);
  } else {
    ASSERT_EQ(m.shape, DEM::SampleMetrics::Shape::Box);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(m.size[a] / 0.01, 1., 0.02) << "axis " << a;
  }
  std::printf("[ metrics  ] %s: coordination %.3f, volume fraction %.4f (interior %.4f), "
              "e/e_noise %.2f\n",
              c.name, m.coordination, m.volumeFraction, m.interiorVolumeFraction,
              m.anisotropy / m.anisotropyNoise);
}

INSTANTIATE_TEST_SUITE_P(
    Cooker, CookedSample,
    ::testing::Values(Case{Container::Kind::Cylinder, CookOptions::Method::Dynamic, "cylinder_dynamic"},
                      Case{Container::Kind::Box, CookOptions::Method::Dynamic, "box_dynamic"},
                      Case{Container::Kind::Cylinder, CookOptions::Method::Growth, "cylinder_growth"},
                      Case{Container::Kind::Box, CookOptions::Method::Growth, "box_growth"}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(CookedSample, MonodisperseSamplesAreClearlyMoreAnisotropic) {
  // The ordering the thesis saw with chi = 0 (thesis §3.3.3, Fig 3.8), with the default method:
  // far above the bound e / e_noise < 5 that MeetsTheAcceptanceCriteria holds chi = 0.25 samples
  // to (measured: ~200 and ~250 against ~2).
  for (Container::Kind shape : {Container::Kind::Cylinder, Container::Kind::Box}) {
    const DEM::SampleMetrics& ordered = Cooked(shape, CookOptions::Method::Dynamic, 0.);
    const double ratio = ordered.anisotropy / ordered.anisotropyNoise;
    std::printf("[ metrics  ] %s: e/e_noise %.2f at chi = 0\n",
                shape == Container::Kind::Cylinder ? "cylinder" : "box", ratio);
    EXPECT_GT(ratio, 4. * 5.);
    EXPECT_DOUBLE_EQ(ordered.dispersion, 0.);
  }
}

namespace {

// Bonds that cross the plane x = at of a domain, through their nearest image.
std::size_t BondsCrossing(const DEM::DiscreteDomain& d, double at) {
  const DEM::ElementArrays& e = d.Elements();
  std::size_t count = 0;
  for (std::size_t b = 0; b < d.BondCount(); ++b) {
    const std::uint32_t i = d.Bonds().first[b], j = d.Bonds().second[b];
    const double x1 = e.position.x[i], x2 = x1 + e.Separation(i, j).x();
    count += (std::min(x1, x2) < at) != (std::max(x1, x2) < at);
  }
  return count;
}

} // namespace

TEST(CookedSample, PeriodicBoxIsBondedAcrossItsFacesAsInsideIt) {
  // cooker box --periodic xz: a 10 mm cube of 3000 elements, walls on y only. A periodic face
  // is no boundary: as many bonds cross it as cross any plane inside (each count ~370, Poisson
  // sigma ~5%: within 20%), and the packing is as dense as the bounded samples' interior.
  CookOptions o = Options(Container::Kind::Box, CookOptions::Method::Growth, 0.25);
  o.periodic = {true, false, true};
  o.surface = CookOptions::Surface::Walls;
  const CompactionCooker::Result r = CompactionCooker::Cook(o);
  const DEM::DiscreteDomain& d = r.domain;
  ASSERT_EQ(d.Periodicity().Axes(), "xz");
  EXPECT_NEAR(d.Periodicity().length.x(), 0.01, 1e-15);
  EXPECT_NEAR(d.Periodicity().length.z(), 0.01, 1e-15);
  EXPECT_FALSE(d.HasElementSet("xMin"));
  EXPECT_TRUE(d.HasElementSet("yMin") && d.HasElementSet("yMax"));
  const double lower = d.Periodicity().lower.x();
  double inside = 0.;
  for (const double f : {0.25, 0.5, 0.75}) inside += BondsCrossing(d, lower + f * 0.01) / 3.;
  // The face is x = lower and, seen from the other side, x = lower + period.
  const double face =
      static_cast<double>(BondsCrossing(d, lower) + BondsCrossing(d, lower + 0.01));
  EXPECT_GT(inside, 150.);
  EXPECT_NEAR(face / inside, 1., 0.2) << face << " bonds cross the face, " << inside << " inside";
  const DEM::SampleMetrics m = DEM::SampleMetrics::Compute(d);
  ASSERT_EQ(m.shape, DEM::SampleMetrics::Shape::Box);
  EXPECT_NEAR(m.size.y() / 0.01, 1., 0.02);
  // Fewer surface elements than a bounded box (5.9 - 6.5): its bulk's coordination, the
  // isostatic 6 of jammed frictionless spheres plus the near contacts the tolerance bonds.
  EXPECT_GE(m.coordination, 5.9);
  EXPECT_LE(m.coordination, 6.8);
  EXPECT_GE(m.interiorVolumeFraction, 0.62);
  EXPECT_LE(m.interiorVolumeFraction, 0.66);
  std::printf("[ metrics  ] periodic xz: coordination %.3f, interior fraction %.4f, e/e_noise "
              "%.2f, bonds across the x face %.0f, across inner planes %.1f\n",
              m.coordination, m.interiorVolumeFraction, m.anisotropy / m.anisotropyNoise, face,
              inside);
}
