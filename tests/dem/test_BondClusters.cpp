// The clusters of bonded elements (thesis Appendix I, the wear particles) against a breadth-first
// search done by hand.
#include "GranOO/DEM/BondClusters.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"

#include <gtest/gtest.h>

#include <queue>
#include <random>

namespace {

using DEM::BondClusters;
using DEM::DiscreteDomain;

DiscreteDomain Chain(int n) {
  DiscreteDomain d;
  for (int i = 0; i < n; ++i) d.AddSphere({1e-3 * i, 0., 0.}, 0.5e-3, 1000.);
  for (int i = 0; i + 1 < n; ++i) d.AddBond(i, i + 1);
  return d;
}

std::vector<std::uint32_t> All(const DiscreteDomain& d) {
  std::vector<std::uint32_t> all(d.ElementCount());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

TEST(BondClusters, BrokenBondsSplitAChain) {
  DiscreteDomain d = Chain(10);
  BondClusters c = BondClusters::Of(d, All(d));
  EXPECT_EQ(c.Count(), 1u);
  d.Break(6); // 0..6 | 7..9
  d.Break(2); // 0..2 | 3..6 | 7..9
  c = BondClusters::Of(d, All(d));
  ASSERT_EQ(c.Count(), 3u);
  EXPECT_EQ(c.size, (std::vector<std::uint32_t>{3, 4, 3}));
  EXPECT_EQ(c.Largest(), 1u);
  EXPECT_EQ(c.label, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 1, 1, 2, 2, 2}));
  // Only bonds between members count: without element 4, 3 and 5..6 are apart.
  c = BondClusters::Of(d, {0, 1, 2, 3, 5, 6, 7, 8, 9});
  EXPECT_EQ(c.size, (std::vector<std::uint32_t>{3, 1, 2, 3}));
}

TEST(BondClusters, EqualABreadthFirstSearchOnARandomGraph) {
  std::mt19937 rng(7);
  DiscreteDomain d;
  const int n = 400;
  for (int i = 0; i < n; ++i) d.AddSphere({1e-3 * i, 0., 0.}, 0.4e-3, 1000.);
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int k = 0; k < 380; ++k) {
    const int i = pick(rng), j = pick(rng);
    if (i != j) d.AddBond(i, j);
  }
  for (std::uint32_t k = 0; k < d.BondCount(); k += 3) d.Break(k);
  const BondClusters c = BondClusters::Of(d, All(d));
  // Reference: breadth-first search over the intact bonds, clusters numbered by first element.
  std::vector<std::vector<int>> next(n);
  for (std::uint32_t k = 0; k < d.BondCount(); ++k)
    if (!d.Bonds().broken[k]) {
      next[d.Bonds().first[k]].push_back(d.Bonds().second[k]);
      next[d.Bonds().second[k]].push_back(d.Bonds().first[k]);
    }
  std::vector<int> label(n, -1);
  int count = 0;
  for (int s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    std::queue<int> todo;
    todo.push(s);
    label[s] = count;
    while (!todo.empty()) {
      const int i = todo.front();
      todo.pop();
      for (const int j : next[i])
        if (label[j] < 0) label[j] = count, todo.push(j);
    }
    ++count;
  }
  ASSERT_EQ(c.Count(), static_cast<std::size_t>(count));
  for (int i = 0; i < n; ++i) EXPECT_EQ(c.label[i], static_cast<std::uint32_t>(label[i])) << i;
}

} // namespace
