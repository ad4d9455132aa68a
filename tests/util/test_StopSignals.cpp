// Util::StopSignals: inside the scope SIGINT and SIGTERM are recorded instead of ending the
// process; outside it (or inactive) the handlers installed before are in force again.
#include "GranOO/Util/StopSignals.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace {

volatile std::sig_atomic_t outerSeen = 0;
extern "C" void Outer(int signal) { outerSeen = signal; }

// Installs Outer for SIGINT and SIGTERM for the test's duration, then the default again.
class StopSignalsTest : public ::testing::Test {
protected:
  void SetUp() override {
    outerSeen = 0;
    std::signal(SIGINT, Outer);
    std::signal(SIGTERM, Outer);
  }
  void TearDown() override {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
};

TEST_F(StopSignalsTest, RecordsTheSignalInsteadOfTheOuterHandler) {
  {
    const Util::StopSignals scope;
    EXPECT_EQ(Util::StopSignals::Requested(), 0);
    std::raise(SIGTERM);
    EXPECT_EQ(Util::StopSignals::Requested(), SIGTERM);
    std::raise(SIGINT);
    EXPECT_EQ(Util::StopSignals::Requested(), SIGINT);
    EXPECT_EQ(outerSeen, 0);
  }
  std::raise(SIGTERM);
  EXPECT_EQ(outerSeen, SIGTERM) << "the outer handler is not back";
}

TEST_F(StopSignalsTest, ANewScopeStartsWithNoSignal) {
  {
    const Util::StopSignals first;
    std::raise(SIGINT);
  }
  const Util::StopSignals second;
  EXPECT_EQ(Util::StopSignals::Requested(), 0);
}

TEST_F(StopSignalsTest, AnInactiveScopeLeavesTheHandlersAlone) {
  const Util::StopSignals inactive(false);
  std::raise(SIGINT);
  EXPECT_EQ(outerSeen, SIGINT);
}

} // namespace
