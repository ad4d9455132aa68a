#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace DEM {

// A named, homogeneous set of domain objects (elements or bonds), stored as sorted indices into
// the domain's arrays (thesis §2.4.2, Fig 2.11). The domain owns every set, keeps their names
// unique, removes destroyed objects from all of them and answers which sets hold a given object.
template <class Tag> class SetOf {
public:
  SetOf() = default;
  explicit SetOf(std::string id) : id_(std::move(id)) {}

  const std::string& GetId() const { return id_; }
  std::size_t Size() const { return items_.size(); }
  bool Empty() const { return items_.empty(); }
  const std::vector<std::uint32_t>& Items() const { return items_; }
  auto begin() const { return items_.begin(); }
  auto end() const { return items_.end(); }

  void Add(std::uint32_t index) {
    auto it = std::lower_bound(items_.begin(), items_.end(), index);
    if (it == items_.end() || *it != index) items_.insert(it, index);
  }
  void Remove(std::uint32_t index) {
    auto it = std::lower_bound(items_.begin(), items_.end(), index);
    if (it != items_.end() && *it == index) items_.erase(it);
  }
  bool Contains(std::uint32_t index) const {
    return std::binary_search(items_.begin(), items_.end(), index);
  }
  // Applies an index renumbering (newIndex[old] or UINT32_MAX for a removed object).
  void Renumber(const std::vector<std::uint32_t>& newIndex) {
    std::vector<std::uint32_t> kept;
    kept.reserve(items_.size());
    for (auto i : items_)
      if (newIndex[i] != UINT32_MAX) kept.push_back(newIndex[i]);
    std::sort(kept.begin(), kept.end());
    items_ = std::move(kept);
  }
  bool operator==(const SetOf& o) const { return id_ == o.id_ && items_ == o.items_; }

  template <class Archive> void serialize(Archive& ar, unsigned /*version*/) {
    ar& id_;
    ar& items_;
  }

private:
  std::string id_;
  std::vector<std::uint32_t> items_;
};

struct ElementTag {};
struct BondTag {};
using ElementSet = SetOf<ElementTag>;
using BondSet = SetOf<BondTag>;

} // namespace DEM
