#include "GranOO/Util/CommandLine.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace {

// The command line "program ARGS...".
Util::CommandLine Parsed(const std::string& program, const std::map<std::string, int>& flags,
                         std::vector<std::string> args, std::size_t positionals = 0) {
  args.insert(args.begin(), program);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return Util::CommandLine(program, flags, static_cast<int>(argv.size()), argv.data(), 1,
                           positionals);
}

// "tool ARGS..." with the flags --threads, --count, --refinements, --x (1 value).
Util::CommandLine Parse(std::vector<std::string> args) {
  return Parsed("tool", {{"--threads", 1}, {"--count", 1}, {"--refinements", 1}, {"--x", 1}},
                std::move(args));
}

std::string ErrorOf(const Util::CommandLine& c, long (*read)(const Util::CommandLine&)) {
  try {
    read(c);
  } catch (const Util::Error& e) {
    return e.Message();
  }
  return "";
}

long Threads(const Util::CommandLine& c) { return c.Threads(2); }
long Refinements(const Util::CommandLine& c) { return c.Integer("--refinements", 8, 0, 1000); }

} // namespace

TEST(CommandLine, ThreadsInRangeAndDefault) {
  EXPECT_EQ(Parse({"--threads", "3"}).Threads(2), 3);
  EXPECT_EQ(Parse({}).Threads(2), 2);
  EXPECT_EQ(Parse({"--threads", "4096"}).Threads(2), 4096);
}

// A value that would overflow an int (or is not an integer) is refused before any conversion,
// naming the option and its range.
TEST(CommandLine, ThreadsOutOfRangeRefusedWithTheRange) {
  for (const char* bad : {"0", "-1", "4097", "1e12", "2.5", "nan", "inf", "two"}) {
    const std::string message = ErrorOf(Parse({"--threads", bad}), Threads);
    EXPECT_NE(message.find("--threads"), std::string::npos) << bad << ": " << message;
    if (std::string(bad) != "two" && std::string(bad) != "nan" && std::string(bad) != "inf")
      EXPECT_NE(message.find("[1, 4096]"), std::string::npos) << bad << ": " << message;
  }
}

TEST(CommandLine, IntegerAcceptsItsBoundsOnly) {
  EXPECT_EQ(Refinements(Parse({"--refinements", "0"})), 0);
  EXPECT_EQ(Refinements(Parse({"--refinements", "1000"})), 1000);
  EXPECT_EQ(Refinements(Parse({})), 8);
  EXPECT_NE(ErrorOf(Parse({"--refinements", "-1"}), Refinements).find("[0, 1000]"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Parse({"--refinements", "1001"}), Refinements).find("[0, 1000]"),
            std::string::npos);
}

TEST(CommandLine, CountIsPositive) {
  EXPECT_EQ(Parse({"--count", "30000"}).Count("--count"), 30000);
  EXPECT_EQ(Parse({"--count", "3e4"}).Count("--count"), 30000);
  EXPECT_THROW(Parse({"--count", "0"}).Count("--count"), Util::Error);
  EXPECT_THROW(Parse({"--count", "1e16"}).Count("--count"), Util::Error);
  EXPECT_THROW(Parse({}).Count("--count"), Util::Error); // missing, no fallback
}

// "--x --threads 2": --x lacks its value, rather than taking "--threads" as it.
TEST(CommandLine, DeclaredFlagWhereAValueIsDueIsAMissingValue) {
  try {
    Parse({"--x", "--threads", "2"});
    FAIL() << "no error";
  } catch (const Util::Error& e) {
    EXPECT_EQ(e.Message(), "option --x needs 1 value(s)");
  }
  EXPECT_EQ(Parse({"--x", "-0.5"}).Number("--x"), -0.5); // a negative number is a value
}

TEST(CommandLine, AllowRefusesTheOptionsOfOtherCommands) {
  const Util::CommandLine c = Parse({"--x", "1", "--count", "3"});
  EXPECT_NO_THROW(c.Allow({"--x", "--count"}, "tool a"));
  try {
    c.Allow({"--x"}, "tool b");
    FAIL() << "no error";
  } catch (const Util::Error& e) {
    EXPECT_EQ(e.Message(), "unknown option '--count' for tool b");
  }
}

namespace {

// "run FILE [-D a=b]... [--threads N] [--quiet]": one positional, a repeatable short flag.
Util::CommandLine ParseRun(std::vector<std::string> args) {
  return Parsed("run", {{"-D", Util::CommandLine::Repeatable}, {"--threads", 1}, {"--quiet", 0}},
                std::move(args), 1);
}

std::string ParseError(const std::vector<std::string>& args) {
  try {
    ParseRun(args);
  } catch (const Util::Error& e) {
    return e.Message() + " | " + e.Hint();
  }
  return "";
}

} // namespace

TEST(CommandLine, RepeatableJoinedAndPositionalArguments) {
  const Util::CommandLine c =
      ParseRun({"-D", "a=1", "in.inp", "-Db=2", "--threads=3", "-D", "c=x=y", "--quiet"});
  EXPECT_EQ(c.All("-D"), (std::vector<std::string>{"a=1", "b=2", "c=x=y"}));
  EXPECT_EQ(c.Threads(1), 3);
  EXPECT_TRUE(c.Has("--quiet"));
  EXPECT_EQ(c.Positionals(), (std::vector<std::string>{"in.inp"}));
  EXPECT_TRUE(ParseRun({}).All("-D").empty());
  EXPECT_TRUE(ParseRun({}).Positionals().empty());
}

TEST(CommandLine, SurplusTwiceGivenAndMisspeltArgumentsAreRefused) {
  EXPECT_NE(ParseError({"a.inp", "b.inp"}).find("unexpected argument 'b.inp' (after 'a.inp')"),
            std::string::npos);
  EXPECT_NE(ParseError({"--threads", "2", "--threads", "3"}).find("--threads is given twice"),
            std::string::npos);
  EXPECT_NE(ParseError({"--quite"}).find("unknown option '--quite' | did you mean '--quiet'?"),
            std::string::npos)
      << ParseError({"--quite"});
  EXPECT_THROW(ParseRun({"--threads="}).Threads(1), Util::Error); // an empty joined value
}
