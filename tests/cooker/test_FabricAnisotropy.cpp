// The anisotropy measure e of thesis eq 3.7 and its noise level (DEM::FabricAnisotropy).
#include "GranOO/DEM/FabricAnisotropy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

Eigen::Vector3d RandomDirection(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  return Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
}

// For M random directions counted in both antipodal facets, f_i = C/(2M) with C the count of
// the pair {i, i'}: e / e_noise is a sum of 160 squared, nearly independent normal deviates over
// its mean, a chi-square with 159 degrees of freedom (the counts sum to M) over 159:
// relative standard deviation sqrt(2/159) = 0.112.
const double Sigma = std::sqrt(2. / 159.);

} // namespace

TEST(FabricAnisotropy, NoiseIsTheExpectationForRandomDirections) {
  const auto& sphere = DEM::GeodesicSphere::Standard();
  // (1 - 2 sum p_i^2) / (2 N M): with near-equal facets, ~(1 - 2/N) / (2 N M)
  const double noise = DEM::FabricAnisotropy::NoiseFor(30000, sphere);
  EXPECT_NEAR(noise * 2. * 320. * 30000., 1. - 2. / 320., 2e-4);
  EXPECT_TRUE(std::isinf(DEM::FabricAnisotropy::NoiseFor(0, sphere)));
}

TEST(FabricAnisotropy, RandomDirectionsGiveTheNoiseLevel) {
  std::mt19937_64 random(2012);
  const int trials = 40, m = 30000;
  double sum = 0.;
  for (int t = 0; t < trials; ++t) {
    DEM::FabricAnisotropy fabric;
    for (int k = 0; k < m; ++k) fabric.Add(RandomDirection(random));
    const double ratio = fabric.Value() / fabric.Noise();
    EXPECT_NEAR(ratio, 1., 5. * Sigma) << "trial " << t;
    sum += ratio;
  }
  // the mean of 40 trials: 1 within 4 standard deviations of a mean
  EXPECT_NEAR(sum / trials, 1., 4. * Sigma / std::sqrt(trials));
}

TEST(FabricAnisotropy, TheSignOfADirectionDoesNotMatter) {
  std::mt19937_64 random(5);
  DEM::FabricAnisotropy a, b;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d d = RandomDirection(random);
    a.Add(d);
    b.Add(k % 2 ? -d : d);
  }
  EXPECT_EQ(a.Counts(), b.Counts());
  EXPECT_DOUBLE_EQ(a.Value(), b.Value());
  EXPECT_EQ(a.ContactCount(), 1000u);
}

TEST(FabricAnisotropy, LatticeContactsAreStronglyAnisotropic) {
  // The 6 contact directions of a face-centred cubic lattice (and the 3 of a simple cubic one),
  // slightly perturbed, repeated as in a 10,000-element lattice sample.
  std::mt19937_64 random(3);
  std::normal_distribution<double> jitter(0., 0.01);
  const Eigen::Vector3d fcc[6] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
  DEM::FabricAnisotropy lattice, cubic;
  for (int k = 0; k < 60000; ++k) {
    const Eigen::Vector3d noise(jitter(random), jitter(random), jitter(random));
    lattice.Add(fcc[k % 6].normalized() + noise);
    cubic.Add(Eigen::Vector3d::Unit(k % 3) + noise);
  }
  EXPECT_GT(lattice.Value() / lattice.Noise(), 100.);
  EXPECT_GT(cubic.Value() / cubic.Noise(), 100.);
}

TEST(FabricAnisotropy, ModerateFabricIsDetected) {
  // Directions drawn with density 1 + a P2(cos theta) about z, a = 0.3 (a mild compaction fabric):
  // detected at M = 30,000 contacts (expected e / e_noise ~ 1 + 2 a^2 M / (5 N) = 4.4).
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> uniform(0., 1.);
  DEM::FabricAnisotropy fabric;
  const double a = 0.3;
  while (fabric.ContactCount() < 30000) {
    const Eigen::Vector3d d = RandomDirection(random);
    const double c = d.z();
    if (uniform(random) * (1. + a) < 1. + a * 0.5 * (3. * c * c - 1.)) fabric.Add(d);
  }
  EXPECT_GT(fabric.Value() / fabric.Noise(), 1. + 6. * Sigma);
}
