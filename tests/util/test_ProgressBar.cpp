#include "GranOO/Util/ProgressBar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

using Util::ProgressBar;

namespace {

// A clock the test moves by hand.
struct FakeClock {
  double now = 100.0;
  ProgressBar::Clock Function() {
    return [this] { return now; };
  }
};

long Count(const std::string& text, char c) {
  return static_cast<long>(std::count(text.begin(), text.end(), c));
}

} // namespace

TEST(ProgressBar, FormatsTheDocumentedExampleLine) {
  // 4200 of 10000 done at 1234 it/s: elapsed 4200/1234 s; ETA 5800/1234 = 4.70 s -> "00:04".
  EXPECT_EQ(ProgressBar::FormatLine(4200, 10000, 4200.0 / 1234.0, "it"),
            "[ 42%] 4200/10000 it  1234 it/s  ETA 00:04");
}

TEST(ProgressBar, FormatsStartEndAndUnknownTotals) {
  EXPECT_EQ(ProgressBar::FormatLine(0, 10, 0.0, "it"), "[  0%] 0/10 it  -- it/s  ETA --:--");
  // 10 of 10 in 4 s: 2.5 it/s, nothing left.
  EXPECT_EQ(ProgressBar::FormatLine(10, 10, 4.0, "it"), "[100%] 10/10 it  2.5 it/s  ETA 00:00");
  // Unknown total: count and rate only. 300 in 2 s = 150 it/s.
  EXPECT_EQ(ProgressBar::FormatLine(300, 0, 2.0, "steps"), "300 steps  150 steps/s");
  // Counts past the total are shown as the total.
  EXPECT_EQ(ProgressBar::FormatLine(12, 10, 1.0, "it"), "[100%] 10/10 it  10.0 it/s  ETA 00:00");
}

TEST(ProgressBar, FormatsDurationsAndRates) {
  EXPECT_EQ(ProgressBar::FormatDuration(0.0), "00:00");
  EXPECT_EQ(ProgressBar::FormatDuration(59.9), "00:59"); // truncated
  EXPECT_EQ(ProgressBar::FormatDuration(754.0), "12:34");
  EXPECT_EQ(ProgressBar::FormatDuration(3723.0), "1:02:03"); // 1 h 2 min 3 s
  EXPECT_EQ(ProgressBar::FormatRate(0.5), "0.50");
  EXPECT_EQ(ProgressBar::FormatRate(12.46), "12.5");
  EXPECT_EQ(ProgressBar::FormatRate(1234.4), "1234");
  EXPECT_EQ(ProgressBar::FormatRate(1.234e6), "1.23M");
}

TEST(ProgressBar, SilentWhenNotATerminal) {
  std::ostringstream out;
  FakeClock clock;
  {
    ProgressBar bar(100, ProgressBar::Options{}, out, /*isTerminal=*/false, clock.Function());
    EXPECT_FALSE(bar.IsActive());
    for (int i = 0; i <= 100; ++i) {
      clock.now += 1.0;
      bar.Update(i);
    }
    bar.Finish();
  }
  EXPECT_TRUE(out.str().empty());
}

TEST(ProgressBar, SilentWhenQuiet) {
  std::ostringstream out;
  FakeClock clock;
  ProgressBar::Options options;
  options.quiet = true;
  ProgressBar bar(100, options, out, /*isTerminal=*/true, clock.Function());
  bar.Update(50);
  bar.Finish();
  EXPECT_TRUE(out.str().empty());
}

TEST(ProgressBar, RedrawsAtMostFourTimesASecond) {
  std::ostringstream out;
  FakeClock clock;
  ProgressBar bar(1000, ProgressBar::Options{}, out, /*isTerminal=*/true, clock.Function());
  // 100 updates 0.01 s apart = 1 s: drawn at t = 0, 0.25, 0.5, 0.75 (plus 1e-2 rounding slack).
  for (int i = 1; i <= 100; ++i) {
    bar.Update(i);
    clock.now += 0.01;
  }
  const long draws = Count(out.str(), '\r');
  EXPECT_GE(draws, 4);
  EXPECT_LE(draws, 5);
  EXPECT_EQ(Count(out.str(), '\n'), 0);
  bar.Finish();
  EXPECT_EQ(out.str().back(), '\n');
  bar.Finish(); // idempotent
  EXPECT_EQ(Count(out.str(), '\n'), 1);
}

TEST(ProgressBar, DrawsRateAndEtaFromTheInjectedClock) {
  std::ostringstream out;
  FakeClock clock;
  ProgressBar bar(10000, ProgressBar::Options{}, out, /*isTerminal=*/true, clock.Function());
  clock.now += 2.0;
  bar.Update(5000); // 2500 it/s, 5000 left -> 2 s
  EXPECT_EQ(out.str(), "\r[ 50%] 5000/10000 it  2500 it/s  ETA 00:02");
}
