// The abraded-surface detection of thesis Appendix K (DEM::ExternalSurface): the lowest element
// of every column of a lattice with holes, and a brute force over the grid's lines in a
// periodic domain.
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/ExternalSurface.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <random>

namespace {

using DEM::DiscreteDomain;
using Eigen::Vector3d;

constexpr double R = 1e-3;

std::vector<std::uint32_t> All(const DiscreteDomain& d) {
  std::vector<std::uint32_t> all(d.ElementCount());
  std::iota(all.begin(), all.end(), 0u);
  return all;
}

TEST(ExternalSurface, LowestElementOfEveryColumnOfALatticeWithHoles) {
  // 6 x 5 x 6 spheres 2R apart, y up; the bottom two layers miss random elements. Seen along
  // -y, the surface is the lowest element left in each column (i, k): a grid step below R
  // puts a node inside every column's disc, and no line crosses two columns (centres 2R apart).
  DiscreteDomain d;
  std::mt19937 rng(4);
  std::bernoulli_distribution hole(0.4);
  std::map<std::pair<int, int>, std::uint32_t> lowest;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k) {
        if (j < 2 && hole(rng)) continue;
        const std::uint32_t e = d.AddSphere(2. * R * Vector3d(i, j, k), R, 2500.);
        lowest.emplace(std::make_pair(i, k), e); // the first added is the lowest
      }
  std::vector<std::uint32_t> expected;
  for (const auto& [column, e] : lowest) expected.push_back(e);
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(expected.size(), 36u);
  for (const double spacing : {0.7 * R, 0.45 * R})
    EXPECT_EQ(DEM::ExternalSurface::Find(d, All(d), Vector3d(0, -1, 0), spacing), expected);
  // Seen from above instead: the top layer.
  const std::vector<std::uint32_t> top = DEM::ExternalSurface::Find(d, All(d), Vector3d(0, 2, 0), 0.7 * R);
  ASSERT_EQ(top.size(), 36u);
  for (const std::uint32_t e : top) EXPECT_NEAR(d.Elements().position.y[e], 8. * R, 1e-15);
}

TEST(ExternalSurface, PeriodicDomainMatchesABruteForceOverTheGridLines) {
  // Spheres of radii R to 1.3 R at random heights in a cell periodic along x and z (positions
  // shifted by whole periods: any image is a valid position). The grid tiles each period with
  // n = round(L / spacing) nodes; for every node, the lowest sphere its vertical line crosses
  // (nearest images) must be in the surface, and nothing else.
  DEM::PeriodicBox box;
  box.periodic = {true, false, true};
  box.lower = Vector3d(-2 * R, 0, 1 * R);
  box.length = Vector3d(13 * R, 0, 11 * R);
  DiscreteDomain d;
  d.SetPeriodicity(box);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0., 1.);
  std::uniform_int_distribution<int> shift(-2, 2);
  for (int n = 0; n < 150; ++n)
    d.AddSphere(Vector3d(box.lower.x() + (u(rng) + shift(rng)) * box.length.x(), 6 * R * u(rng),
                         box.lower.z() + (u(rng) + shift(rng)) * box.length.z()),
                R * (1. + 0.3 * u(rng)), 2500.);
  const double spacing = 0.8 * R;
  const long nx = std::lround(box.length.x() / spacing), nz = std::lround(box.length.z() / spacing);
  std::vector<std::uint32_t> expected;
  const DEM::ElementArrays& e = d.Elements();
  for (long a = 0; a < nx; ++a)
    for (long c = 0; c < nz; ++c) {
      const Vector3d node(box.lower.x() + a * box.length.x() / nx, 0.,
                          box.lower.z() + c * box.length.z() / nz);
      std::uint32_t found = UINT32_MAX;
      for (std::uint32_t i = 0; i < e.Size(); ++i) {
        const Vector3d off = box.Separation(node, e.position.Get(i));
        if (off.x() * off.x() + off.z() * off.z() >= e.radius[i] * e.radius[i]) continue;
        if (found == UINT32_MAX || e.position.y[i] < e.position.y[found]) found = i;
      }
      if (found != UINT32_MAX) expected.push_back(found);
    }
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  ASSERT_GT(expected.size(), 40u);
  EXPECT_EQ(DEM::ExternalSurface::Find(d, All(d), Vector3d(0, -1, 0), spacing), expected);
}

TEST(ExternalSurface, RefusesADirectionAlongAPeriodicAxis) {
  DiscreteDomain d;
  DEM::PeriodicBox box;
  box.periodic = {true, false, false};
  box.length = Vector3d(10 * R, 0, 0);
  d.SetPeriodicity(box);
  d.AddSphere(Vector3d::Zero(), R, 2500.);
  EXPECT_THROW(DEM::ExternalSurface::Find(d, All(d), Vector3d(1, 0, 0), R), Util::Error);
  EXPECT_THROW(DEM::ExternalSurface::Find(d, All(d), Vector3d(0, -1, 0.5), R), Util::Error);
  EXPECT_THROW(DEM::ExternalSurface::Find(d, All(d), Vector3d(0, -1, 0), 0.), Util::Error);
  EXPECT_EQ(DEM::ExternalSurface::Find(d, All(d), Vector3d(0, -1, 0), R).size(), 1u);
}

} // namespace
