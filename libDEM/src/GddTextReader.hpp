#pragma once

// The text encoding of a .gdd file (DomainFile.cpp), read back.

#include "GddFieldReader.hpp"
#include "GddFormat.hpp"

#include <boost/archive/text_iarchive.hpp>
#include <boost/serialization/string.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <string>
#include <vector>

namespace DEM::Gdd {

class TextReader : public FieldReader<TextReader> {
public:
  TextReader(boost::archive::text_iarchive& ar, std::istream& in, std::uint64_t bound)
      : FieldReader(bound), ar_(ar), in_(in) {}

  template <class W>
  W Value() {
    W value;
    ar_ >> value;
    return value;
  }

  void Text(const std::string& name, std::string& text) {
    field_ = name;
    // Peek at the length Boost is about to read, so a corrupted one cannot make it allocate.
    const auto start = in_.tellg();
    std::uint64_t length = 0;
    if (!(in_ >> length)) throw FormatError("cannot read the length of text '" + name + "'");
    if (length > Bound())
      throw FormatError("implausible length " + std::to_string(length) + " for text '" + name +
                        "'");
    in_.clear();
    in_.seekg(start);
    ar_ >> text;
    if (text.size() != length) throw FormatError("text '" + name + "' is cut short");
  }

  void Doubles(const std::string& name, std::vector<double>& values) {
    field_ = name;
    const std::uint64_t count = Count(name);
    values.clear();
    values.reserve(count);
    for (std::uint64_t i = 0; i < count; ++i) values.push_back(Value<double>());
    const std::uint64_t patches = Count(name);
    for (std::uint64_t p = 0; p < patches; ++p) {
      const auto index = Value<std::uint64_t>(), bits = Value<std::uint64_t>();
      if (index >= count)
        throw FormatError("non-finite value index " + std::to_string(index) + " out of range in '" +
                          name + "'");
      double value;
      std::memcpy(&value, &bits, sizeof value);
      if (std::isfinite(value))
        throw FormatError("non-finite value entry of '" + name + "' holds a finite number");
      values[index] = value;
    }
  }

  template <class T>
  void Integers(const std::string& name, std::vector<T>& values) {
    field_ = name;
    const std::uint64_t count = Count(name);
    values.clear();
    values.reserve(count);
    for (std::uint64_t i = 0; i < count; ++i)
      values.push_back(Narrow<T>(Value<WideOf<T>>(), field_));
  }

private:
  boost::archive::text_iarchive& ar_;
  std::istream& in_;
};

} // namespace DEM::Gdd
