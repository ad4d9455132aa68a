// DEM::SampleMetrics: partial sphere volumes, equivalent shapes and the figures of lattices.
#include "GranOO/DEM/SampleMetrics.hpp"

#include "LatticeCooker.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using DEM::SampleMetrics;
const double Ball = 4. / 3. * M_PI; // unit sphere volume

double Cap(double r, double h) { return M_PI * h * h * (3. * r - h) / 3.; } // cap of height h

} // namespace

// Cut spheres are integrated by Gauss-Legendre quadrature split at the kinks of the integrand:
// relative accuracy ~1e-6 (the slice areas have (rho - d)^(3/2) edges).
const double Quadrature = 1e-5 * Ball;

TEST(SampleMetrics, SphereInBoxMatchesClosedForms) {
  const Eigen::Vector3d lo(-10, -10, -10), hi(10, 10, 10);
  EXPECT_DOUBLE_EQ(SampleMetrics::SphereInBox({0, 0, 0}, 1., lo, hi), Ball);
  EXPECT_DOUBLE_EQ(SampleMetrics::SphereInBox({20, 0, 0}, 1., lo, hi), 0.);
  // cut by one face at distance 0.3 from the centre: the sphere less a cap of height 0.7
  EXPECT_NEAR(SampleMetrics::SphereInBox({9.7, 0, 0}, 1., lo, hi), Ball - Cap(1., 0.7), Quadrature);
  EXPECT_NEAR(SampleMetrics::SphereInBox({0, -10.4, 0}, 1., lo, hi), Cap(1., 0.6), Quadrature);
  // centred on an edge: a quarter; on a corner: an eighth
  EXPECT_NEAR(SampleMetrics::SphereInBox({10, 10, 0}, 2., lo, hi), Ball * 8. / 4., 8. * Quadrature);
  EXPECT_NEAR(SampleMetrics::SphereInBox({10, -10, 10}, 2., lo, hi), Ball * 8. / 8., 8. * Quadrature);
  // a slab thinner than the sphere: two caps removed
  EXPECT_NEAR(SampleMetrics::SphereInBox({0, 0, 0}, 1., {-0.5, -5, -5}, {0.5, 5, 5}),
              Ball - 2. * Cap(1., 0.5), Quadrature);
}

TEST(SampleMetrics, SphereInCylinderMatchesClosedForms) {
  // cylinder x in [0, 10], radius 5 about (y, z) = (1, 2)
  auto in = [](const Eigen::Vector3d& c, double r) {
    return SampleMetrics::SphereInCylinder(c, r, 0., 10., 1., 2., 5.);
  };
  EXPECT_DOUBLE_EQ(in({5, 1, 2}, 1.), Ball);
  EXPECT_DOUBLE_EQ(in({5, 7.5, 2}, 1.), 0.);
  EXPECT_NEAR(in({0.2, 1, 2}, 1.), Ball - Cap(1., 0.8), Quadrature); // cut by an end
  // a sphere of radius 1 centred on the lateral surface of a cylinder of radius 1000: a half
  EXPECT_NEAR(SampleMetrics::SphereInCylinder({0, 1000, 0}, 1., -5, 5, 0, 0, 1000.), Ball / 2., 2e-3);
  // the cylinder inside a big sphere: its own volume
  EXPECT_NEAR(SampleMetrics::SphereInCylinder({0, 0, 0}, 10., -1, 1, 0, 0, 1.), 2. * M_PI, 1e3 * Quadrature);
}

TEST(SampleMetrics, LatticeBoxHasTheFccFigures) {
  // A face-centred cubic packing cut to a box: fraction 0.7405 inside, coordination close to 12
  // (less at the faces), every contact along one of 6 directions: e >> e_noise.
  const DEM::DiscreteDomain d = LatticeCooker::Box(Eigen::Vector3d(0.01, 0.01, 0.01), 20000, 2201.);
  const SampleMetrics m = SampleMetrics::Compute(d);
  EXPECT_EQ(m.shape, SampleMetrics::Shape::Box);
  EXPECT_EQ(m.elements, d.ElementCount());
  EXPECT_EQ(m.bonds, d.BondCount());
  EXPECT_NEAR(m.coordination, 2. * d.BondCount() / d.ElementCount(), 1e-12);
  EXPECT_GT(m.coordination, 10.);
  EXPECT_NEAR(m.interiorVolumeFraction, M_PI / (3. * std::sqrt(2.)), 0.01);
  EXPECT_DOUBLE_EQ(m.dispersion, 0.);
  EXPECT_GT(m.anisotropy / m.anisotropyNoise, 100.);
  EXPECT_NEAR(m.interiorMargin, 4. * m.radiusMean, 1e-15);
}

TEST(SampleMetrics, LatticeCylinderUsesTheEquivalentCylinder) {
  const DEM::DiscreteDomain d = LatticeCooker::Cylinder(0.02, 0.005, 20000, 2201.);
  const SampleMetrics m = SampleMetrics::Compute(d);
  ASSERT_EQ(m.shape, SampleMetrics::Shape::Cylinder);
  EXPECT_NEAR(m.length, 0.02, 0.02 * 0.05);
  EXPECT_NEAR(m.radius, 0.005, 0.005 * 0.05);
  EXPECT_NEAR(m.volume, M_PI * m.radius * m.radius * m.length, 1e-18);
  EXPECT_NEAR(m.interiorVolumeFraction, M_PI / (3. * std::sqrt(2.)), 0.015);
  EXPECT_GT(m.volumeFraction, 0.55);
}

TEST(SampleMetrics, ChainHasNoShape) {
  const DEM::DiscreteDomain d = LatticeCooker::Chain(5, 0.001, 2201.);
  const SampleMetrics m = SampleMetrics::Compute(d);
  EXPECT_EQ(m.shape, SampleMetrics::Shape::None);
  EXPECT_EQ(m.bonds, 4u);
  EXPECT_DOUBLE_EQ(m.coordination, 8. / 5.);
  EXPECT_DOUBLE_EQ(m.volumeFraction, 0.);
  EXPECT_EQ(m.anisotropyContacts, 4u);
}
