#pragma once

// What the .gdd encoders and decoders share (DomainFile.cpp describes the format).

#include <sys/mman.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace DEM::Gdd {

// A defect of a file's content, turned into a Util::Error naming the file by DomainFile::Load.
struct FormatError : std::runtime_error {
  explicit FormatError(const std::string& message, std::string hintText = {})
      : std::runtime_error(message), hint(std::move(hintText)) {}
  std::string hint;
};

template <class T, bool = std::is_enum_v<T>>
struct Underlying {
  using type = T;
};
template <class T>
struct Underlying<T, true> {
  using type = std::underlying_type_t<T>;
};

// A single integer travels as a 64-bit value of the same signedness, range-checked on load.
template <class T>
using WideOf = std::conditional_t<std::is_signed_v<typename Underlying<T>::type>, std::int64_t,
                                  std::uint64_t>;

template <class T>
T Narrow(WideOf<T> wide, const std::string& field) {
  using U = typename Underlying<T>::type;
  bool inRange = wide <= static_cast<WideOf<T>>(std::numeric_limits<U>::max());
  if constexpr (std::is_signed_v<U>)
    inRange = inRange && wide >= static_cast<WideOf<T>>(std::numeric_limits<U>::min());
  if (!inRange)
    throw FormatError("value " + std::to_string(wide) + " out of range in '" + field + "'");
  return static_cast<T>(static_cast<U>(wide));
}

// Transparent huge pages for a block of at least 4 MB not yet touched (Linux madvise; where
// they are off or unknown, nothing changes): on a large sample the first touch of the arrays
// is much of a load, and huge pages make it 512 times fewer page faults (and the passes over
// the arrays fewer TLB misses).
inline void AdviseHugePages(void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t page = 4096;
  if (bytes < (std::size_t{4} << 20)) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(page - 1);
  ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

} // namespace DEM::Gdd
