// The 320-facet geodesic sphere of the anisotropy measure (thesis §3.3.3, GAP-18).
#include "GranOO/DEM/GeodesicSphere.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace {

const DEM::GeodesicSphere& Sphere() { return DEM::GeodesicSphere::Standard(); }

double Mean(const std::vector<double>& v) {
  double s = 0.;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

} // namespace

TEST(GeodesicSphere, HasTheFacetCountsOfTwentyTimesFourToTheSubdivisions) {
  EXPECT_EQ(DEM::GeodesicSphere(0).FacetCount(), 20u);
  EXPECT_EQ(DEM::GeodesicSphere(1).FacetCount(), 80u);
  EXPECT_EQ(Sphere().FacetCount(), 320u);
}

TEST(GeodesicSphere, SolidAnglesSumToFourPiAndAreNearlyEqual) {
  const auto& s = Sphere();
  std::vector<double> omega;
  double total = 0.;
  for (std::size_t i = 0; i < s.FacetCount(); ++i) {
    omega.push_back(s.SolidAngle(i));
    total += s.SolidAngle(i);
    EXPECT_GT(s.SolidAngle(i), 0.);
  }
  EXPECT_NEAR(total, 4. * M_PI, 1e-12);
  const double mean = Mean(omega);
  EXPECT_NEAR(mean, 4. * M_PI / 320., 1e-14);
  double var = 0.;
  for (double w : omega) var += (w - mean) * (w - mean);
  const double relativeStd = std::sqrt(var / 320.) / mean;
  // Spherical triangles of one recursive midpoint subdivision: within -7% .. +19% of the mean,
  // relative standard deviation 8.6%.
  EXPECT_LT(relativeStd, 0.09);
  EXPECT_GT(*std::min_element(omega.begin(), omega.end()) / mean, 0.92);
  EXPECT_LT(*std::max_element(omega.begin(), omega.end()) / mean, 1.20);
}

TEST(GeodesicSphere, VerticesAreUnitAndFacetsOrientedOutwards) {
  const auto& s = Sphere();
  for (std::size_t i = 0; i < s.FacetCount(); ++i) {
    const auto& t = s.Facet(i);
    for (const auto& v : t) EXPECT_NEAR(v.norm(), 1., 1e-14);
    EXPECT_GT(t[0].dot(t[1].cross(t[2])), 0.);
  }
}

TEST(GeodesicSphere, EveryFacetHoldsItsCentroidAndHasAnAntipode) {
  const auto& s = Sphere();
  std::set<std::size_t> antipodes;
  for (std::size_t i = 0; i < s.FacetCount(); ++i) {
    const auto& t = s.Facet(i);
    const Eigen::Vector3d c = (t[0] + t[1] + t[2]).normalized();
    EXPECT_EQ(s.FacetOf(c), i);
    EXPECT_EQ(s.FacetOf(-c), s.Antipode(i));
    EXPECT_EQ(s.Antipode(s.Antipode(i)), i);
    EXPECT_NE(s.Antipode(i), i);
    EXPECT_NEAR(s.SolidAngle(s.Antipode(i)), s.SolidAngle(i), 1e-14);
    antipodes.insert(s.Antipode(i));
  }
  EXPECT_EQ(antipodes.size(), 320u);
}

TEST(GeodesicSphere, FacetsTileTheSphere) {
  // Random directions land in a facet whose three great circles hold them, and the share of
  // each facet matches its solid angle (chi-square over 320 cells).
  const auto& s = Sphere();
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  const int m = 320000;
  std::vector<int> count(320, 0);
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3d d(normal(random), normal(random), normal(random));
    const std::size_t f = s.FacetOf(d);
    const auto& t = s.Facet(f);
    const Eigen::Vector3d u = d.normalized();
    for (int e = 0; e < 3; ++e) EXPECT_GE(u.dot(t[e].cross(t[(e + 1) % 3])), -1e-12);
    ++count[f];
  }
  double chi2 = 0.;
  for (std::size_t i = 0; i < 320; ++i) {
    const double expected = m * s.SolidAngle(i) / (4. * M_PI);
    chi2 += (count[i] - expected) * (count[i] - expected) / expected;
  }
  // 319 degrees of freedom: mean 319, standard deviation 25; 6 sigma
  EXPECT_LT(chi2, 319. + 6. * 25.3);
  EXPECT_GT(chi2, 319. - 6. * 25.3);
}

TEST(GeodesicSphere, DirectionsOnEdgesAndVerticesGetOneFacetDeterministically) {
  const auto& s = Sphere();
  const auto& t = s.Facet(17);
  for (const Eigen::Vector3d& d : {t[0], Eigen::Vector3d((t[0] + t[1]).normalized())}) {
    const std::size_t f = s.FacetOf(d);
    EXPECT_LT(f, 320u);
    EXPECT_EQ(s.FacetOf(d), f);
    EXPECT_EQ(s.FacetOf(3. * d), f); // the length does not matter
  }
}
