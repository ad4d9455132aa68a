#include "GranOO/Util/StringConversion.hpp"

#include "GranOO/Util/StringDistance.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace Util {
namespace {

// from_chars does not accept a leading '+'; strip exactly one (but keep "+-1" invalid).
std::string WithoutPlus(const std::string& text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') return text.substr(1);
  return text;
}

template <class T> std::optional<T> ParseWith(const std::string& raw) {
  const std::string text = WithoutPlus(StringConversion::Trim(raw));
  if (text.empty()) return std::nullopt;
  T value{};
  const char* end = text.data() + text.size();
  const auto [stop, status] = std::from_chars(text.data(), end, value);
  if (status != std::errc() || stop != end) return std::nullopt;
  return value;
}

} // namespace

std::string StringConversion::Trim(const std::string& text) {
  const char* blanks = " \t\r\n";
  const std::size_t first = text.find_first_not_of(blanks);
  if (first == std::string::npos) return {};
  const std::size_t last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

std::string StringConversion::ToText(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::optional<double> StringConversion::ToDouble(const std::string& text) {
  const std::optional<double> value = ParseWith<double>(text);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  return value;
}

std::optional<int> StringConversion::ToInt(const std::string& text) { return ParseWith<int>(text); }

std::optional<long> StringConversion::ToLong(const std::string& text) {
  return ParseWith<long>(text);
}

std::optional<bool> StringConversion::ToBool(const std::string& text) {
  const std::string word = StringDistance::ToLower(Trim(text));
  if (word == "yes" || word == "true" || word == "on" || word == "1") return true;
  if (word == "no" || word == "false" || word == "off" || word == "0") return false;
  return std::nullopt;
}

} // namespace Util
