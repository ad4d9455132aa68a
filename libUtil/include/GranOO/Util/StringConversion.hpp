#pragma once

#include <optional>
#include <string>

namespace Util {

// Locale-independent conversion of input text to typed values. Surrounding blanks are ignored;
// anything else left over makes the conversion fail (std::nullopt), so "1.e9x" is not a number.
class StringConversion {
public:
  StringConversion() = delete;

  // A finite decimal or scientific number ("1.e9", "-0.5", "+3", "2E-3"). "nan", "inf" and
  // values beyond the double range are rejected.
  static std::optional<double> ToDouble(const std::string& text);
  // A whole number in the range of the type, no decimal point ("3.0" is rejected).
  static std::optional<int> ToInt(const std::string& text);
  static std::optional<long> ToLong(const std::string& text);
  // yes/no, true/false, on/off, 1/0, case-insensitive.
  static std::optional<bool> ToBool(const std::string& text);

  // The shortest text that reads back as exactly value ("-1", "1e+09", "0.1").
  static std::string ToText(double value);

  static std::string Trim(const std::string& text);
};

} // namespace Util
