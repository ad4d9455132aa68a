#pragma once

// The composite fields of a .gdd file, written alike by every encoding through the primitives
// of Encoder (Integer, Text, Doubles, Integers).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace DEM::Gdd {

template <class Encoder>
class FieldWriter {
public:
  // A fixed group of scalars, stored like an array of doubles.
  template <class... D>
  void Scalars(const std::string& name, const D&... values) {
    Self().Doubles(name, std::vector<double>{values...});
  }

  void Texts(const std::string& name, const std::vector<std::string>& texts) {
    Self().Integer(name, static_cast<std::uint64_t>(texts.size()));
    for (const std::string& text : texts) Self().Text(name, text);
  }

  // A set is its name then its indices.
  template <class Set>
  void Sets(const std::string& name, const std::map<std::string, Set>& sets) {
    Self().Integer(name, static_cast<std::uint64_t>(sets.size()));
    for (const auto& [id, set] : sets) {
      Self().Text(name, id);
      Self().Integers(name, set.Items());
    }
  }

private:
  Encoder& Self() { return static_cast<Encoder&>(*this); }
};

} // namespace DEM::Gdd
