#pragma once

#include <cstddef>
#include <string>

namespace Util {

// Writes `size` bytes to "<path>.tmp.<pid>" and renames it over `path`: a reader sees either
// the old content or the complete new one, never a half-written file. With `sync` the data
// and the rename are flushed to disk first (a crash then leaves one of the two as well);
// frequent outputs whose loss in a crash is harmless (VTK frames) may skip it. Errors are
// Util::Error naming the file.
void WriteFileAtomically(const std::string& path, const char* data, std::size_t size,
                         bool sync = true);
inline void WriteFileAtomically(const std::string& path, const std::string& bytes,
                                bool sync = true) {
  WriteFileAtomically(path, bytes.data(), bytes.size(), sync);
}

} // namespace Util
