#pragma once

#include <signal.h>

namespace Util {

// While an active StopSignals lives, SIGINT and SIGTERM only record themselves: a long loop asks
// Requested() at a point where it can save its work, then stops. The handlers are installed
// without SA_RESTART, so a blocking call (wait, sleep) returns early with EINTR. The previous
// handlers come back on destruction. Handlers are process-wide: one scope at a time.
class StopSignals {
public:
  explicit StopSignals(bool active = true);
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The last of the two signals received since the scope began, or 0.
  static int Requested();

private:
  bool active_;
  struct sigaction previousInt_ {}, previousTerm_ {};
};

} // namespace Util
