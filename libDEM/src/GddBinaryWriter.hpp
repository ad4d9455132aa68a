#pragma once

// The binary encoding of a .gdd file (DomainFile.cpp): the values' own bytes through a Boost
// binary archive. An array is its count, a layout byte (0: every value follows; 1: all its
// values have the same bits, and that one value follows) and the values.

#include "GddFieldWriter.hpp"
#include "GddFormat.hpp"

#include <boost/archive/binary_oarchive.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace DEM::Gdd {

class BinaryWriter : public FieldWriter<BinaryWriter> {
public:
  explicit BinaryWriter(boost::archive::binary_oarchive& ar) : ar_(ar) {}

  template <class T>
  void Integer(const std::string&, const T& value) {
    Save(static_cast<WideOf<T>>(value));
  }
  void Text(const std::string&, const std::string& text) {
    Save(static_cast<std::uint64_t>(text.size()));
    ar_.save_binary(text.data(), text.size());
  }
  void Doubles(const std::string&, const std::vector<double>& values) { Array(values); }
  template <class T>
  void Integers(const std::string&, const std::vector<T>& values) {
    Array(values);
  }

  // The layout byte Array writes for `values`.
  template <class T>
  static bool Uniform(const std::vector<T>& values) {
    for (const T& v : values)
      if (std::memcmp(&v, &values.front(), sizeof(T)) != 0) return false;
    return !values.empty();
  }

private:
  template <class T>
  void Save(const T& value) {
    ar_.save_binary(&value, sizeof value);
  }

  template <class T>
  void Array(const std::vector<T>& values) {
    Save(static_cast<std::uint64_t>(values.size()));
    const bool uniform = Uniform(values);
    Save(static_cast<std::uint8_t>(uniform ? 1 : 0));
    if (uniform)
      Save(values.front());
    else
      ar_.save_binary(values.data(), values.size() * sizeof(T));
  }

  boost::archive::binary_oarchive& ar_;
};

} // namespace DEM::Gdd
