#pragma once

#include <string>

namespace Util {

// Writes `bytes` to "<path>.tmp.<pid>", syncs it and renames it over `path`: a reader sees the
// old content or the complete new one, never a half-written file. Throws Util::Error naming the
// file.
void WriteFileAtomically(const std::string& path, const std::string& bytes);

} // namespace Util
