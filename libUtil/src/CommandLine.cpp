#include "GranOO/Util/CommandLine.hpp"

#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringConversion.hpp"
#include "GranOO/Util/StringDistance.hpp"

#include <algorithm>
#include <cmath>

namespace Util {

namespace {

// The flag of "--flag=value" or "-Xvalue" when it takes one value, else nothing.
std::optional<std::pair<std::string, std::string>> Joined(const std::map<std::string, int>& flags,
                                                          const std::string& arg) {
  const auto single = [&](const std::string& flag) {
    const auto it = flags.find(flag);
    return it != flags.end() && (it->second == 1 || it->second == CommandLine::Repeatable);
  };
  const std::size_t equals = arg.find('=');
  if (arg.compare(0, 2, "--") == 0 && equals != std::string::npos &&
      single(arg.substr(0, equals)))
    return std::pair{arg.substr(0, equals), arg.substr(equals + 1)};
  if (arg.size() > 2 && arg[0] == '-' && arg[1] != '-' && single(arg.substr(0, 2)))
    return std::pair{arg.substr(0, 2), arg.substr(2)};
  return std::nullopt;
}

} // namespace

CommandLine::CommandLine(std::string program, const std::map<std::string, int>& flags, int argc,
                         char* argv[], int first, std::size_t positionals)
    : program_(std::move(program)) {
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (const auto joined = Joined(flags, arg)) {
      Add(flags, joined->first, {joined->second});
      continue;
    }
    const auto it = flags.find(arg);
    if (it == flags.end()) {
      if (!arg.empty() && arg[0] != '-' && positionals_.size() < positionals) {
        positionals_.push_back(arg);
        continue;
      }
      const bool option = !arg.empty() && arg[0] == '-';
      std::vector<std::string> names;
      for (const auto& [name, count] : flags) names.push_back(name);
      const std::string guess =
          option ? StringDistance::DidYouMean(StringDistance::ClosestNames(arg, names)) : "";
      throw Error(option
                      ? "unknown option '" + arg + "'"
                      : "unexpected argument '" + arg + "'" +
                            (positionals_.empty() ? std::string()
                                                  : " (after '" + positionals_.back() + "')"),
                  {}, (guess.empty() ? std::string() : guess + ' ') + HelpHint());
    }
    const int count = it->second == Repeatable ? 1 : it->second;
    std::vector<std::string> values;
    for (int k = 0; k < count; ++k) {
      if (i + 1 >= argc || flags.count(argv[i + 1]))
        throw Error("option " + arg + " needs " + std::to_string(count) + " value(s)", {},
                    HelpHint());
      values.push_back(argv[++i]);
    }
    Add(flags, arg, values);
  }
}

void CommandLine::Add(const std::map<std::string, int>& flags, const std::string& flag,
                      const std::vector<std::string>& values) {
  std::vector<std::string>& stored = values_[flag];
  if (!stored.empty() && flags.at(flag) != Repeatable)
    throw Error("option " + flag + " is given twice", {}, "give it once; " + HelpHint());
  stored.insert(stored.end(), values.begin(), values.end());
}

std::vector<std::string> CommandLine::All(const std::string& flag) const {
  const std::vector<std::string>* v = Values(flag);
  return v ? *v : std::vector<std::string>{};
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
