#pragma once

#include "GranOO/DEM/QuaternionArray.hpp"
#include "GranOO/DEM/Vec3Array.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace DEM {

// Following a removal (DiscreteDomain::RemoveElements) with its renumbering newIndex: the new
// index of each old object, UINT32_MAX for a removed one.

// A per-object array keeps the entries of the objects that remain, in order.
template <class T> void KeepIf(std::vector<T>& values, const std::vector<std::uint32_t>& newIndex) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (newIndex[i] != UINT32_MAX) values[out++] = values[i];
  values.resize(out);
}
inline void KeepIf(Vec3Array& a, const std::vector<std::uint32_t>& newIndex) {
  for (std::vector<double>* c : {&a.x, &a.y, &a.z}) KeepIf(*c, newIndex);
}
inline void KeepIf(QuaternionArray& a, const std::vector<std::uint32_t>& newIndex) {
  for (std::vector<double>* c : {&a.w, &a.x, &a.y, &a.z}) KeepIf(*c, newIndex);
}

// A list of items that name objects (indexOf(item), a reference to its index) keeps the items
// whose object remains, renumbered, in order.
template <class Item, class IndexOf>
void KeepRenumbered(std::vector<Item>& items, const std::vector<std::uint32_t>& newIndex,
                    IndexOf indexOf) {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::uint32_t renumbered = newIndex[indexOf(items[k])];
    if (renumbered == UINT32_MAX) continue;
    indexOf(items[k]) = renumbered;
    if (kept != k) items[kept] = std::move(items[k]);
    ++kept;
  }
  items.resize(kept);
}
inline void KeepRenumbered(std::vector<std::uint32_t>& indices,
                           const std::vector<std::uint32_t>& newIndex) {
  KeepRenumbered(indices, newIndex, [](std::uint32_t& i) -> std::uint32_t& { return i; });
}

} // namespace DEM
