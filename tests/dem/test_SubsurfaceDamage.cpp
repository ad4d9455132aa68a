// The lapping post-processing (thesis §4.4.1, eqs 4.19-4.22): DEM::SubsurfaceDamage (the
// abraded surface and the depth of every micro-crack under it) and DEM::DamageProfile (the
// depth histogram, its exponential fits and c90).
//
// The synthetic block: 16 x 16 columns of touching spheres (radius r, spacing s = 2r), periodic
// along X and Z, each column starting at the height of a known rough surface
// f(x, z) = A sin(2 pi x / L) cos(2 pi z / L), bonded vertically and to the same layer of the
// neighbouring columns. A horizontal bond of layer j lies, by construction, at depth r + j s
// under the surface interpolated between its two columns. Cracks are drawn on those bonds with
// probability q exp(-b depth), a known exponential law.
#include "GranOO/DEM/DamageProfile.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/SubsurfaceDamage.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <vector>

namespace {

constexpr int Columns = 16, Layers = 90;
constexpr double S = 0.625e-6, R = S / 2., L = Columns * S; // m
constexpr double A = 3e-6;                                  // m, surface amplitude
constexpr double B = 0.13e6, Q = 0.5;                       // 1/m: the thesis's b; probability
constexpr double Bin = 2.5e-6;                              // m, the thesis's bins
const double Pi = std::acos(-1.);

double Surface(double x, double z) { return A * std::sin(2. * Pi * x / L) * std::cos(2. * Pi * z / L); }

struct SyntheticBlock {
  DEM::DiscreteDomain domain;
  std::vector<std::uint32_t> members;
  std::map<std::uint32_t, double> depthOfBond; // the horizontal bonds' constructed depths
};

SyntheticBlock Build() {
  SyntheticBlock b;
  DEM::DiscreteDomain& d = b.domain;
  const auto index = [](int i, int k, int j) {
    return static_cast<std::uint32_t>((i * Columns + k) * Layers + j);
  };
  for (int i = 0; i < Columns; ++i)
    for (int k = 0; k < Columns; ++k)
      for (int j = 0; j < Layers; ++j) {
        const double x = i * S, z = k * S;
        b.members.push_back(d.AddSphere({x, Surface(x, z) + R + j * S, z}, R, 2200.));
      }
  for (int i = 0; i < Columns; ++i)
    for (int k = 0; k < Columns; ++k)
      for (int j = 0; j < Layers; ++j) {
        if (j + 1 < Layers) d.AddBond(index(i, k, j), index(i, k, j + 1));
        for (const auto& [ni, nk] : {std::pair{(i + 1) % Columns, k}, {i, (k + 1) % Columns}})
          b.depthOfBond[d.AddBond(index(i, k, j), index(ni, nk, j))] = R + j * S;
      }
  DEM::PeriodicBox box;
  box.periodic = {true, false, true};
  box.lower = {0., 0., 0.}; // the grid's nodes on the columns' axes
  box.length = {L, 0., L};
  d.SetPeriodicity(box);
  return b;
}

// Breaks the horizontal bonds with probability Q exp(-B depth); returns how many broke.
std::size_t DrawCracks(SyntheticBlock& b, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(0., 1.);
  std::size_t broken = 0;
  for (const auto& [bond, depth] : b.depthOfBond)
    if (uniform(random) < Q * std::exp(-B * depth)) b.domain.Break(bond), ++broken;
  return broken;
}

TEST(SubsurfaceDamage, SurfaceIsTheKnownRoughSurface) {
  SyntheticBlock b = Build();
  const DEM::SubsurfaceDamage damage = DEM::SubsurfaceDamage::Measure(b.domain, b.members, S, 0.);
  EXPECT_EQ(damage.BlockElements(), b.members.size());
  ASSERT_EQ(damage.NodeHeights().size(), static_cast<std::size_t>(Columns * Columns));
  // On the 16 x 16 nodes sin^2 cos^2 averages 1/4: rms = A/2; the nodes reach +-A: pv = 2 A.
  EXPECT_NEAR(damage.Rms(), A / 2., 1e-9 * A);
  EXPECT_NEAR(damage.PeakToValley(), 2. * A, 1e-9 * A);
  EXPECT_NEAR(damage.MeanHeight(), 0., 1e-9 * A);
  for (const double x : {0., 3. * S, 7.5 * S, L - 0.5 * S, L + 2. * S})
    for (const double z : {0., 5. * S, 11.25 * S})
      if (std::fmod(x / S, 1.) == 0. && std::fmod(z / S, 1.) == 0.) {
        EXPECT_NEAR(damage.Height(x, z), Surface(x, z), 1e-9 * A) << x << " " << z;
      }
  // Between nodes, linear along each axis: half-way between two nodes, their mean.
  EXPECT_NEAR(damage.Height(2.5 * S, 3. * S),
              0.5 * (Surface(2. * S, 3. * S) + Surface(3. * S, 3. * S)), 1e-9 * A);
}

TEST(SubsurfaceDamage, EveryCrackDepthIsItsConstructedDepth) {
  SyntheticBlock b = Build();
  const std::size_t broken = DrawCracks(b, 7);
  const DEM::SubsurfaceDamage damage = DEM::SubsurfaceDamage::Measure(b.domain, b.members, S, 0.);
  ASSERT_EQ(damage.Cracks().size(), broken);
  EXPECT_EQ(damage.ClippedCracks(), 0u);
  for (const DEM::SubsurfaceDamage::Crack& c : damage.Cracks())
    ASSERT_NEAR(c.depth, b.depthOfBond.at(c.bond), 1e-9 * S) << "bond " << c.bond;
}

TEST(SubsurfaceDamage, ProfileRecoversTheExponentialLawWithinFivePercent) {
  SyntheticBlock b = Build();
  const std::size_t broken = DrawCracks(b, 11);
  ASSERT_GT(broken, 2500u);
  const DEM::DamageProfile p =
      DEM::DamageProfile::Of(DEM::SubsurfaceDamage::Measure(b.domain, b.members, S, 0.).Depths(), Bin);
  // Each bin holds four layers (depths r + j s, j = 4k ... 4k + 3): the expected count of bin k
  // is C exp(-B Bin k), C = 2 Columns^2 Q sum_m exp(-B (r + m s)), so a = C exp(B Bin / 2) at
  // the bins' centres.
  double c = 0.;
  for (int m = 0; m < 4; ++m) c += 2. * Columns * Columns * Q * std::exp(-B * (R + m * S));
  const double a = c * std::exp(B * Bin / 2.), c90 = std::log(10.) / B;
  EXPECT_EQ(p.samples, broken);
  EXPECT_NEAR(p.b, B, 0.05 * B);
  EXPECT_NEAR(p.a, a, 0.05 * a);
  EXPECT_NEAR(p.c90, c90, 0.05 * c90);
  EXPECT_NEAR(p.bLikelihood, B, 0.05 * B);
  EXPECT_NEAR(p.c90Likelihood, c90, 0.05 * c90);
  EXPECT_GT(p.rSquared, 0.95);
}

TEST(SubsurfaceDamage, WearIsNotThePartAndItsCracksDoNotCount) {
  SyntheticBlock b = Build();
  // A bonded pair below the block, its bond broken: a wear fragment in the film.
  const std::uint32_t w1 = b.domain.AddSphere({2. * S, -10. * S, 2. * S}, R, 2200.);
  const std::uint32_t w2 = b.domain.AddSphere({3. * S, -10. * S, 2. * S}, R, 2200.);
  const std::uint32_t wb = b.domain.AddBond(w1, w2);
  b.domain.AddBond(w1, w2);
  b.domain.Break(wb);
  b.members.push_back(w1), b.members.push_back(w2);
  const DEM::SubsurfaceDamage damage = DEM::SubsurfaceDamage::Measure(b.domain, b.members, S, 0.);
  EXPECT_EQ(damage.BlockElements(), b.members.size() - 2);
  EXPECT_TRUE(damage.Cracks().empty());
  EXPECT_NEAR(damage.Height(2. * S, 2. * S), Surface(2. * S, 2. * S), 1e-9 * A);
}

TEST(SubsurfaceDamage, AProbeBallDoesNotFallIntoThePoresOfAFlatFace) {
  // One flat layer of touching spheres on a square lattice of step 2r, and a sphere above a
  // pore: the lines through the pores (the cell centres, distance sqrt(2) r from four
  // spheres) miss the layer and reach the upper sphere; a ball of radius r rising there stops
  // on the four spheres, its top at y - sqrt((2r)^2 - 2 r^2) + r = y - (sqrt(2) - 1) r.
  DEM::DiscreteDomain d;
  std::vector<std::uint32_t> members;
  const int n = 8;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) members.push_back(d.AddSphere({2. * R * i, R, 2. * R * k}, R, 2200.));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      d.AddBond(members[i * n + k], members[((i + 1) % n) * n + k]);
      d.AddBond(members[i * n + k], members[i * n + (k + 1) % n]);
    }
  const std::uint32_t above = d.AddSphere({R, 3. * R, R}, R, 2200.); // over the pore (R, R)
  d.AddBond(above, members[0]);
  members.push_back(above);
  DEM::PeriodicBox box;
  box.periodic = {true, false, true};
  box.length = {2. * R * n, 0., 2. * R * n};
  d.SetPeriodicity(box);
  const double pore = R - (std::sqrt(2.) - 1.) * R; // the ball's top over a pore
  const DEM::SubsurfaceDamage ball = DEM::SubsurfaceDamage::Measure(d, members, R, R);
  EXPECT_NEAR(ball.Height(0., 0.), 0., 1e-9 * R);   // under a sphere: its lowest point
  EXPECT_NEAR(ball.Height(R, R), pore, 1e-9 * R);   // over the pore the sphere above covers
  EXPECT_NEAR(ball.Height(3. * R, 5. * R), pore, 1e-9 * R);
  EXPECT_NEAR(ball.PeakToValley(), pore, 1e-9 * R);
  // Lines: the one through the pore under the upper sphere reaches its lowest point, 2 R above
  // the face (the others through pores reach nothing and take the mean).
  const DEM::SubsurfaceDamage lines = DEM::SubsurfaceDamage::Measure(d, members, R, 0.);
  EXPECT_NEAR(lines.Height(R, R), 2. * R, 1e-9 * R);
  EXPECT_NEAR(lines.PeakToValley(), 2. * R, 1e-9 * R);
}

TEST(SubsurfaceDamage, RefusesABlockThatIsNotPeriodicAlongXAndZ) {
  DEM::DiscreteDomain d;
  const std::vector<std::uint32_t> members{d.AddSphere({0., 0., 0.}, R, 2200.)};
  EXPECT_THROW(DEM::SubsurfaceDamage::Measure(d, members, S, 0.), Util::Error);
}

TEST(DamageProfile, ExactExponentialQuantiles) {
  // Depths at the quantiles (i + 1/2) / n of an exponential law of decay B.
  const int n = 4000;
  std::vector<double> depths;
  for (int i = 0; i < n; ++i) depths.push_back(-std::log(1. - (i + 0.5) / n) / B);
  const DEM::DamageProfile p = DEM::DamageProfile::Of(depths, Bin);
  const double c90 = std::log(10.) / B;
  EXPECT_NEAR(p.bLikelihood, B, 0.005 * B);
  EXPECT_NEAR(p.b, B, 0.02 * B);
  // Bin k's expected count n (1 - exp(-B Bin)) exp(-B Bin k), at its centre: a = 2 n sinh(B Bin / 2).
  EXPECT_NEAR(p.a, 2. * n * std::sinh(B * Bin / 2.), 0.02 * n * B * Bin);
  EXPECT_NEAR(p.c90Empirical, c90, 0.005 * c90);
  EXPECT_NEAR(p.c90, c90, 0.02 * c90);
  double total = 0.;
  for (const double k : p.counts) total += k;
  EXPECT_EQ(total, n);
}

TEST(DamageProfile, EmptyAndBadInput) {
  const DEM::DamageProfile empty = DEM::DamageProfile::Of({}, Bin);
  EXPECT_EQ(empty.samples, 0u);
  EXPECT_TRUE(std::isnan(empty.c90));
  const DEM::DamageProfile one = DEM::DamageProfile::Of({1e-6}, Bin); // one bin: no fit
  EXPECT_TRUE(std::isnan(one.b));
  EXPECT_NEAR(one.bLikelihood, 1e6, 1e-6);
  std::vector<double> few; // nine cracks in three bins: too few to fit, the likelihood remains
  for (int i = 0; i < 9; ++i) few.push_back((0.5 + i % 3) * Bin);
  const DEM::DamageProfile nine = DEM::DamageProfile::Of(few, Bin);
  EXPECT_TRUE(std::isnan(nine.b) && std::isnan(nine.c90));
  EXPECT_NEAR(nine.bLikelihood, 1. / (1.5 * Bin), 1e-9 / Bin);
  few.push_back(0.5 * Bin);
  EXPECT_FALSE(std::isnan(DEM::DamageProfile::Of(few, Bin).b));
  EXPECT_THROW(DEM::DamageProfile::Of({1e-6}, 0.), Util::Error);
  EXPECT_THROW(DEM::DamageProfile::Of({-1e-6}, Bin), Util::Error);
  EXPECT_THROW(DEM::DamageProfile::Of({std::nan("")}, Bin), Util::Error);
}

} // namespace
