#include "Output.hpp"

#include "GranOO/Util/Json.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace App {

std::string NumberText(double value) { return Util::StringConversion::ToText(value); }

std::string JsonNumber(double value) { return Util::Json::Number(value); }

std::string JsonString(const std::string& text) { return Util::Json::String(text); }

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string Join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? separator : std::string()) + parts[i];
  return out;
}

} // namespace App
