#pragma once

#include <string>

namespace Util {

// The bits of JSON that GranOO writes (results.json, `--json` outputs).
struct Json {
  // A number as the shortest text that reads back as the same double; NaN and infinities,
  // which JSON cannot hold, become null.
  static std::string Number(double value);
  // A quoted string with the escapes of RFC 8259.
  static std::string String(const std::string& text);
};

} // namespace Util
