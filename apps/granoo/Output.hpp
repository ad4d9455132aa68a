#pragma once

#include <string>
#include <vector>

// Small text helpers shared by the granoo subcommands.
namespace App {

// The shortest "%.Ng" text (N <= 17) that reads back as the same double; "nan", "inf" as is.
std::string NumberText(double value);
// A JSON number; NaN and infinities, which JSON cannot hold, become null.
std::string JsonNumber(double value);
// A quoted, escaped JSON string.
std::string JsonString(const std::string& text);
// A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string CsvField(const std::string& text);
// "a;b;c"
std::string Join(const std::vector<std::string>& parts, const std::string& separator);

} // namespace App
