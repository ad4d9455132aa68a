#include "GranOO/DEM/BondClusters.hpp"

#include <algorithm>
#include <numeric>

namespace DEM {

namespace {

// Disjoint sets over 0..n-1, union by size and path halving.
class DisjointSets {
public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  std::uint32_t Find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void Join(std::uint32_t a, std::uint32_t b) {
    a = Find(a), b = Find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

private:
  std::vector<std::uint32_t> parent_, size_;
};

} // namespace

std::uint32_t BondClusters::Largest() const {
  return static_cast<std::uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
}

BondClusters BondClusters::Of(const DiscreteDomain& domain,
                              const std::vector<std::uint32_t>& members) {
  constexpr std::uint32_t None = UINT32_MAX;
  std::vector<std::uint32_t> slot(domain.ElementCount(), None); // element -> member position
  for (std::size_t k = 0; k < members.size(); ++k) slot[members[k]] = static_cast<std::uint32_t>(k);
  DisjointSets sets(members.size());
  const BondArrays& b = domain.Bonds();
  for (std::size_t k = 0; k < b.Size(); ++k) {
    if (b.broken[k]) continue;
    const std::uint32_t i = slot[b.first[k]], j = slot[b.second[k]];
    if (i != None && j != None) sets.Join(i, j);
  }
  BondClusters clusters;
  std::vector<std::uint32_t> number(members.size(), None); // root -> cluster
  for (std::uint32_t k = 0; k < members.size(); ++k) {
    std::uint32_t& id = number[sets.Find(k)];
    if (id == None) {
      id = static_cast<std::uint32_t>(clusters.size.size());
      clusters.size.push_back(0);
    }
    clusters.label.push_back(id);
    ++clusters.size[id];
  }
  return clusters;
}

} // namespace DEM
