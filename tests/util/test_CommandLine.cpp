#include "GranOO/Util/CommandLine.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

// A command line "tool ARGS..." with the flags --threads, --count, --refinements, --x (1 value).
Util::CommandLine Parse(std::vector<std::string> args) {
  args.insert(args.begin(), "tool");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return Util::CommandLine(
      "tool", {{"--threads", 1}, {"--count", 1}, {"--refinements", 1}, {"--x", 1}},
      static_cast<int>(argv.size()), argv.data());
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
