#pragma once

// A private folder for a fuzz target's files (made once per process, under the temporary
// directory), and the one-call write of a fuzz input into it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace Fuzz {

inline const std::string& Workspace() {
  static const std::string folder = [] {
    std::string pattern = "/tmp/granoo_fuzz_XXXXXX";
    if (!::mkdtemp(pattern.data())) std::abort();
    return pattern;
  }();
  return folder;
}

inline std::string WriteFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = Workspace() + "/" + name;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) std::abort();
  if (size > 0) std::fwrite(data, 1, size, file);
  std::fclose(file);
  return path;
}

} // namespace Fuzz
