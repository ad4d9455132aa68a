#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace Util {

// The options of an application's command line: each `--flag` takes a declared number of
// values; a flag of one value may also be written `--flag=value`, and a short one `-Xvalue`
// (`-Dname=value`); a Repeatable flag takes one value each time it is given. Arguments that
// are not options are the positional ones (up to the declared number). Errors are Util::Error
// with the hint "run '<program> --help'" (and a "did you mean" for a misspelt flag): an
// undeclared flag, a flag given twice, a missing value (a declared flag where a value is due
// counts as one missing), a surplus argument, a missing option asked for, a value that is not
// a finite number (or not an integer in range where one is asked for).
class CommandLine {
public:
  static constexpr int Repeatable = -1;
  // flags: each option and how many values follow it (or Repeatable). Arguments from
  // argv[first] on; at most `positionals` of them are not options.
  CommandLine(std::string program, const std::map<std::string, int>& flags, int argc,
              char* argv[], int first = 1, std::size_t positionals = 0);

  bool Has(const std::string& flag) const { return values_.count(flag) > 0; }
  // Every value of a Repeatable flag, in order (none when it is not given).
  std::vector<std::string> All(const std::string& flag) const;
  const std::vector<std::string>& Positionals() const { return positionals_; }
  std::string Text(const std::string& flag, std::optional<std::string> fallback = std::nullopt,
                   std::size_t index = 0) const;
  double Number(const std::string& flag, std::optional<double> fallback = std::nullopt,
                std::size_t index = 0) const;
  // An integer in [minimum, maximum], checked before any conversion to a narrower type.
  long Integer(const std::string& flag, std::optional<long> fallback, long minimum,
               long maximum) const;
  // A positive integer (seeds, counts).
  long Count(const std::string& flag, std::optional<long> fallback = std::nullopt) const {
    return Integer(flag, fallback, 1, 1000000000000000L);
  }
  // --threads: 1 to MaxThreads.
  int Threads(long fallback) const {
    return static_cast<int>(Integer("--threads", fallback, 1, MaxThreads));
  }
  static constexpr long MaxThreads = 4096;
  std::string HelpHint() const { return "run '" + program_ + " --help'"; }
  // Util::Error "unknown option '--x' for <what>" for a given flag outside `allowed` (a program
  // whose commands take different options declares their union, then allows each its own).
  void Allow(const std::vector<std::string>& allowed, const std::string& what) const;

private:
  const std::vector<std::string>* Values(const std::string& flag) const;

  void Add(const std::map<std::string, int>& flags, const std::string& flag,
           const std::vector<std::string>& values);

  std::string program_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positionals_;
};

} // namespace Util
