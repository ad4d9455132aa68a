#include "GranOO/Util/Logger.hpp"

#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <thread>
#include <vector>

using Util::Log;
using Util::Logger;

namespace {

// Sends the log to a string for the test's duration, then restores stderr and the level.
class LoggerTest : public ::testing::Test {
protected:
  void SetUp() override { Logger::SetSink(&out_); }
  void TearDown() override {
    Logger::SetSink(nullptr);
    Logger::SetLevel(Logger::Level::Info);
  }
  std::ostringstream out_;
};

} // namespace

TEST_F(LoggerTest, StreamStyleLineWithPrefix) {
  Log(Logger::Level::Warning) << "time step " << 1e-6 << " s is large";
  EXPECT_EQ(out_.str(), "[warning] time step 1e-06 s is large\n");
}

TEST_F(LoggerTest, ThresholdDropsMoreVerboseLevels) {
  Logger::SetLevel(Logger::Level::Warning);
  Log(Logger::Level::Error) << "e";
  Log(Logger::Level::Warning) << "w";
  Log(Logger::Level::Info) << "i";
  Log(Logger::Level::Debug) << "d";
  EXPECT_EQ(out_.str(), "[error] e\n[warning] w\n");
  Logger::SetLevel(Logger::Level::Debug);
  Log(Logger::Level::Debug) << "d";
  EXPECT_EQ(out_.str(), "[error] e\n[warning] w\n[debug] d\n");
  EXPECT_EQ(Logger::GetLevel(), Logger::Level::Debug);
}

TEST_F(LoggerTest, DefaultThresholdIsInfo) {
  Log(Logger::Level::Info) << "shown";
  Log(Logger::Level::Debug) << "hidden";
  EXPECT_EQ(out_.str(), "[info] shown\n");
}

TEST_F(LoggerTest, MultiLineTextIsPrefixedOnEveryLine) {
  Logger::Write(Logger::Level::Error, "first\nsecond\n");
  EXPECT_EQ(out_.str(), "[error] first\n[error] second\n");
}

TEST_F(LoggerTest, ConcurrentLinesStayWhole) {
  constexpr int threads = 8, lines = 200;
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t)
    workers.emplace_back([t] {
      for (int i = 0; i < lines; ++i)
        Log(Logger::Level::Info) << "thread " << t << " line " << i;
    });
  for (std::thread& worker : workers)
    worker.join();
  std::istringstream in(out_.str());
  std::string line;
  int count = 0;
  while (std::getline(in, line)) {
    ++count;
    EXPECT_EQ(line.rfind("[info] thread ", 0), 0u) << line;
    EXPECT_NE(line.find(" line "), std::string::npos) << line;
  }
  EXPECT_EQ(count, threads * lines);
}

TEST(Logger, ParseLevelAcceptsNamesAndSuggests) {
  EXPECT_EQ(Logger::ParseLevel("DEBUG"), Logger::Level::Debug);
  EXPECT_EQ(Logger::ParseLevel("warning"), Logger::Level::Warning);
  try {
    Logger::ParseLevel("warnig");
    FAIL() << "no error";
  } catch (const Util::Error& error) {
    EXPECT_NE(error.Hint().find("did you mean 'warning'"), std::string::npos) << error.Hint();
  }
}
