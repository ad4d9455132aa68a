#include "GranOO/Util/Json.hpp"

#include "GranOO/Util/StringConversion.hpp"

#include <cmath>
#include <cstdio>

namespace Util {

std::string Json::Number(double value) {
  return std::isfinite(value) ? StringConversion::ToText(value) : std::string("null");
}

std::string Json::String(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
    case '"': out += "\\\""; break;
    case '\\': out += "\\\\"; break;
    case '\b': out += "\\b"; break;
    case '\f': out += "\\f"; break;
    case '\n': out += "\\n"; break;
    case '\r': out += "\\r"; break;
    case '\t': out += "\\t"; break;
    default:
      if (static_cast<unsigned char>(c) < 0x20) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
        out += escaped;
      } else {
        out += c;
      }
    }
  }
  return out + '"';
}

} // namespace Util
