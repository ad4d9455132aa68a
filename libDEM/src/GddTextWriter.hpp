#pragma once

// The text encoding of a .gdd file (DomainFile.cpp): a Boost.Serialization text archive.

#include "GddFieldWriter.hpp"
#include "GddFormat.hpp"

#include <boost/archive/text_oarchive.hpp>
#include <boost/serialization/string.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace DEM::Gdd {

class TextWriter : public FieldWriter<TextWriter> {
public:
  explicit TextWriter(boost::archive::text_oarchive& ar) : ar_(ar) {}

  template <class T>
  void Integer(const std::string&, const T& value) {
    const WideOf<T> wide = static_cast<WideOf<T>>(value);
    ar_ << wide;
  }
  void Text(const std::string&, const std::string& text) { ar_ << text; }

  // Non-finite values (the archive cannot read them back) are written as 0 and listed after
  // the values as (index, IEEE-754 bits) pairs.
  void Doubles(const std::string&, const std::vector<double>& values) {
    const std::uint64_t count = values.size();
    ar_ << count;
    std::vector<std::uint64_t> nonFinite;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double value = values[i];
      if (std::isfinite(value)) {
        ar_ << value;
      } else {
        const double zero = 0.;
        ar_ << zero;
        nonFinite.push_back(i);
      }
    }
    const std::uint64_t patches = nonFinite.size();
    ar_ << patches;
    for (std::uint64_t i : nonFinite) {
      std::uint64_t bits;
      std::memcpy(&bits, &values[i], sizeof bits);
      ar_ << i << bits;
    }
  }

  template <class T>
  void Integers(const std::string& name, const std::vector<T>& values) {
    const std::uint64_t count = values.size();
    ar_ << count;
    for (const T& v : values) Integer(name, v);
  }

private:
  boost::archive::text_oarchive& ar_;
};

} // namespace DEM::Gdd
