#include "GranOO/Util/ProgressBar.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <utility>

namespace Util {
namespace {

std::string Printf(const char* format, double value) {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

} // namespace

ProgressBar::ProgressBar(long long total) : ProgressBar(total, Options{}) {}

ProgressBar::ProgressBar(long long total, Options options)
    : ProgressBar(total, std::move(options), std::cerr, isatty(STDERR_FILENO) == 1,
                  &ProgressBar::SteadySeconds) {}

ProgressBar::ProgressBar(long long total, Options options, std::ostream& out, bool isTerminal,
                         Clock clock)
    : total_(total), options_(std::move(options)), out_(out),
      active_(isTerminal && !options_.quiet), clock_(std::move(clock)), start_(clock_()) {}

ProgressBar::~ProgressBar() {
  try {
    Finish();
  } catch (...) {
    // Progress output is best effort; never throw from a destructor.
  }
}

double ProgressBar::SteadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void ProgressBar::Update(long long done) {
  done_ = done;
  if (!active_ || finished_) return;
  const double now = clock_();
  if (drawn_ && now - lastDraw_ < options_.minInterval) return;
  lastDraw_ = now;
  Draw();
}

void ProgressBar::Finish() {
  if (finished_) return;
  finished_ = true;
  if (!active_) return;
  Draw();
  out_ << '\n' << std::flush;
}

void ProgressBar::Draw() {
  const std::string line = FormatLine(done_, total_, clock_() - start_, options_.unit);
  // Blank what remains of a longer previous line.
  const std::size_t padding = lastWidth_ > line.size() ? lastWidth_ - line.size() : 0;
  out_ << '\r' << line << std::string(padding, ' ') << std::flush;
  lastWidth_ = line.size();
  drawn_ = true;
}

std::string ProgressBar::FormatDuration(double seconds) {
  const long long whole = seconds > 0.0 ? static_cast<long long>(seconds) : 0;
  const long long hours = whole / 3600, minutes = whole / 60 % 60, secs = whole % 60;
  char text[48];
  if (hours > 0)
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", hours, minutes, secs);
  else
    std::snprintf(text, sizeof text, "%02lld:%02lld", minutes, secs);
  return text;
}

std::string ProgressBar::FormatRate(double perSecond) {
  if (perSecond >= 1e6) return Printf("%.2fM", perSecond / 1e6);
  if (perSecond >= 100.0) return Printf("%.0f", perSecond);
  if (perSecond >= 1.0) return Printf("%.1f", perSecond);
  return Printf("%.2f", perSecond);
}

std::string ProgressBar::FormatLine(long long done, long long total, double elapsedSeconds,
                                    const std::string& unit) {
  const bool known = total > 0;
  const long long shown = known ? std::clamp(done, 0LL, total) : std::max(done, 0LL);
  const double rate = elapsedSeconds > 0.0 ? static_cast<double>(shown) / elapsedSeconds : 0.0;
  std::string line;
  if (known) {
    char head[64];
    const long long percent = shown * 100 / total;
    std::snprintf(head, sizeof head, "[%3lld%%] %lld/%lld ", percent, shown, total);
    line = head;
  } else {
    line = std::to_string(shown) + ' ';
  }
  line += unit + "  " + (rate > 0.0 ? FormatRate(rate) : std::string("--")) + ' ' + unit + "/s";
  if (known) {
    const std::string eta = rate > 0.0 ? FormatDuration(static_cast<double>(total - shown) / rate)
                                       : std::string("--:--");
    line += "  ETA " + eta;
  }
  return line;
}

} // namespace Util
