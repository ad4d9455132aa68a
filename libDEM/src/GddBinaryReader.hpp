#pragma once

// The binary encoding of a .gdd file (GddBinaryWriter.hpp), read back. Every read is bounded
// by the bytes left, so a damaged count or length fails cleanly.

#include "GddFieldReader.hpp"
#include "GddFormat.hpp"

#include <boost/archive/binary_iarchive.hpp>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

namespace DEM::Gdd {

class BinaryReader : public FieldReader<BinaryReader> {
public:
  BinaryReader(boost::archive::binary_iarchive& ar, std::uint64_t bytes)
      : FieldReader(bytes), ar_(ar), left_(bytes) {}

  std::uint64_t BytesLeft() const { return left_; }

  template <class T>
  T Value() {
    T value;
    Load(&value, sizeof value);
    return value;
  }

  void Text(const std::string& name, std::string& text) {
    field_ = name;
    text.resize(Count(name));
    Load(text.data(), text.size());
  }

  void Doubles(const std::string& name, std::vector<double>& values) { Array(name, values); }
  // Enumerations come back as they were written; the domain's validation checks their values.
  template <class T>
  void Integers(const std::string& name, std::vector<T>& values) {
    Array(name, values);
  }

private:
  void Load(void* to, std::uint64_t bytes) {
    if (bytes > left_) throw FormatError("ends inside '" + field_ + "'");
    ar_.load_binary(to, bytes);
    left_ -= bytes;
  }

  template <class T>
  void Array(const std::string& name, std::vector<T>& values) {
    field_ = name;
    const std::uint64_t count = Count(name);
    const auto layout = Value<std::uint8_t>();
    if (layout > 1 || (layout == 1 && count == 0))
      throw FormatError("array '" + name + "' has an unknown layout " + std::to_string(layout));
    if (layout == 0 && count > left_ / sizeof(T))
      throw FormatError("ends inside '" + name + "' (" + std::to_string(count) +
                        " entries announced)");
    // Each entry written once (no zero-filling first), on huge pages where the system gives
    // them.
    values.clear();
    values.shrink_to_fit();
    values.reserve(count);
    AdviseHugePages(values.data(), count * sizeof(T));
    if (layout == 1) {
      values.assign(count, Value<T>());
      return;
    }
    T buffer[(1 << 16) / sizeof(T)];
    for (std::uint64_t done = 0; done < count;) {
      const std::uint64_t chunk = std::min<std::uint64_t>(count - done, std::size(buffer));
      Load(buffer, chunk * sizeof(T));
      values.insert(values.end(), buffer, buffer + chunk);
      done += chunk;
    }
  }

  boost::archive::binary_iarchive& ar_;
  std::uint64_t left_;
};

} // namespace DEM::Gdd
