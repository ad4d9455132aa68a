#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace Util {

// One self-overwriting progress line on stderr:
//   "\r[ 42%] 4200/10000 it  1234 it/s  ETA 00:04"
// redrawn at most every Options::minInterval seconds (0.25 s: about four times a second). Silent
// when stderr is not a terminal (output redirected to a file or a pipe) or when quiet.
// The rate is the mean since construction; the ETA is the remaining count at that rate.
class ProgressBar {
public:
  using Clock = std::function<double()>; // monotonic seconds

  struct Options {
    std::string unit = "it";
    bool quiet = false;
    double minInterval = 0.25; // seconds between two redraws
  };

  // total <= 0: unknown total, the line shows the count and the rate only.
  explicit ProgressBar(long long total);
  ProgressBar(long long total, Options options);
  // For tests and embedding: explicit output stream, terminal flag and time source.
  ProgressBar(long long total, Options options, std::ostream& out, bool isTerminal, Clock clock);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Records done items; redraws when the last redraw is older than minInterval.
  void Update(long long done);
  // Draws the final line and ends it with '\n'; later calls do nothing. Called by the destructor.
  void Finish();
  bool IsActive() const { return active_; }

  // The line's text, without '\r' (a pure function: no clock, no output).
  static std::string FormatLine(long long done, long long total, double elapsedSeconds,
                                const std::string& unit);
  // "00:04", "12:34", "1:02:03" (hours when needed); seconds are truncated.
  static std::string FormatDuration(double seconds);
  // "0.50", "12.5", "1234", "1.23M" items per second.
  static std::string FormatRate(double perSecond);
  static double SteadySeconds();

private:
  void Draw();

  long long total_;
  Options options_;
  std::ostream& out_;
  bool active_;
  Clock clock_;
  double start_;
  double lastDraw_ = 0.0;
  bool drawn_ = false;
  long long done_ = 0;
  std::size_t lastWidth_ = 0;
  bool finished_ = false;
};

} // namespace Util
