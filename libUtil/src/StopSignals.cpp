#include "GranOO/Util/StopSignals.hpp"

#include <csignal>

namespace Util {

namespace {

volatile std::sig_atomic_t requested = 0;

extern "C" void RecordStop(int signal) { requested = signal; }

} // namespace

StopSignals::StopSignals(bool active) : active_(active) {
  if (!active_) return;
  requested = 0;
  struct sigaction action {};
  action.sa_handler = RecordStop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previousInt_);
  sigaction(SIGTERM, &action, &previousTerm_);
}

StopSignals::~StopSignals() {
  if (!active_) return;
  sigaction(SIGINT, &previousInt_, nullptr);
  sigaction(SIGTERM, &previousTerm_, nullptr);
}

int StopSignals::Requested() { return requested; }

} // namespace Util
