#pragma once

// The composite fields of a .gdd file, read alike from every encoding through the primitives
// of Decoder (Value, Text, Doubles, Integers), with the checks every decoder makes: counts
// bounded, integers range-checked, set names valid and unique.

#include "GddFormat.hpp"

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace DEM::Gdd {

template <class Decoder>
class FieldReader {
public:
  // `bound` caps every count read (no array can hold more entries than the file has bytes),
  // so that a corrupted count fails cleanly instead of allocating without limit.
  explicit FieldReader(std::uint64_t bound) : bound_(bound) {}

  // The field being read, for the error message of a defect the decoder did not name.
  const std::string& Field() const { return field_; }

  template <class T>
  void Integer(const std::string& name, T& value) {
    field_ = name;
    value = Narrow<T>(Self().template Value<WideOf<T>>(), name);
  }

  template <class... D>
  void Scalars(const std::string& name, D&... values) {
    std::vector<double> stored;
    Self().Doubles(name, stored);
    if (stored.size() != sizeof...(values))
      throw FormatError("'" + name + "' has " + std::to_string(stored.size()) +
                        " values, expected " + std::to_string(sizeof...(values)));
    std::size_t i = 0;
    ((values = stored[i++]), ...);
  }

  void Texts(const std::string& name, std::vector<std::string>& texts) {
    field_ = name;
    texts.assign(Count(name), {});
    for (std::string& text : texts) Self().Text(name, text);
  }

  template <class Set>
  void Sets(const std::string& name, std::map<std::string, Set>& sets) {
    field_ = name;
    const std::uint64_t count = Count(name);
    for (std::uint64_t s = 0; s < count; ++s) {
      std::string id;
      Self().Text(name + " name", id);
      if (id.empty() || id == DiscreteDomain::GlobalSetId)
        throw FormatError("invalid " + name + " name '" + id + "'");
      if (sets.count(id)) throw FormatError("duplicate " + name + " '" + id + "'");
      std::vector<std::uint32_t> items;
      Self().Integers(name + " '" + id + "'", items);
      Set set(id);
      for (auto i : items) set.Add(i);
      sets.emplace(id, std::move(set));
    }
  }

protected:
  std::uint64_t Count(const std::string& name) {
    const auto count = Self().template Value<std::uint64_t>();
    if (count > bound_)
      throw FormatError("implausible entry count " + std::to_string(count) + " for '" + name +
                        "'");
    return count;
  }

  std::uint64_t Bound() const { return bound_; }

  std::string field_;

private:
  Decoder& Self() { return static_cast<Decoder&>(*this); }

  std::uint64_t bound_;
};

} // namespace DEM::Gdd
