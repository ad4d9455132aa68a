#include "GranOO/Util/CommandLine.hpp"

#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <algorithm>
#include <cmath>

namespace Util {

CommandLine::CommandLine(std::string program, const std::map<std::string, int>& flags, int argc,
                         char* argv[], int first)
    : program_(std::move(program)) {
  for (int i = first; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto it = flags.find(flag);
    if (it == flags.end()) throw Error("unknown option '" + flag + "'", {}, HelpHint());
    std::vector<std::string> values;
    for (int k = 0; k < it->second; ++k) {
      if (i + 1 >= argc || flags.count(argv[i + 1]))
        throw Error("option " + flag + " needs " + std::to_string(it->second) + " value(s)", {},
                    HelpHint());
      values.push_back(argv[++i]);
    }
    values_[flag] = values;
  }
}

void CommandLine::Allow(const std::vector<std::string>& allowed, const std::string& what) const {
  for (const auto& [flag, values] : values_)
    if (std::find(allowed.begin(), allowed.end(), flag) == allowed.end())
      throw Error("unknown option '" + flag + "' for " + what, {}, HelpHint());
}

const std::vector<std::string>* CommandLine::Values(const std::string& flag) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? nullptr : &it->second;
}

std::string CommandLine::Text(const std::string& flag, std::optional<std::string> fallback,
                              std::size_t index) const {
  const std::vector<std::string>* v = Values(flag);
  if (!v) {
    if (fallback) return *fallback;
    throw Error("missing option " + flag, {}, HelpHint());
  }
  return v->at(index);
}

double CommandLine::Number(const std::string& flag, std::optional<double> fallback,
                           std::size_t index) const {
  const std::vector<std::string>* v = Values(flag);
  if (!v) {
    if (fallback) return *fallback;
    throw Error("missing option " + flag, {}, HelpHint());
  }
  const std::optional<double> x = StringConversion::ToDouble(v->at(index));
  if (!x || !std::isfinite(*x))
    throw Error("option " + flag + ": '" + v->at(index) + "' is not a number", {}, HelpHint());
  return *x;
}

long CommandLine::Integer(const std::string& flag, std::optional<long> fallback, long minimum,
                          long maximum) const {
  if (!Has(flag) && fallback) return *fallback;
  const double x = Number(flag);
  if (!(x >= static_cast<double>(minimum) && x <= static_cast<double>(maximum)) ||
      x != std::floor(x))
    throw Error("option " + flag + ": '" + Text(flag) + "' is not an integer in [" +
                    std::to_string(minimum) + ", " + std::to_string(maximum) + "]",
                {}, HelpHint());
  return static_cast<long>(x);
}

} // namespace Util
