#pragma once

#include <string>

namespace Util {

// What the machine can give a run, read before anything big is allocated or written, so that
// an absurd size is refused with the memory or disk it would need instead of exhausting them.
class ResourceLimits {
public:
  // Memory the system can give without swapping (MemAvailable of /proc/meminfo; the
  // physical memory where that is unknown), bytes.
  static double AvailableMemory();
  // Space free to an unprivileged writer on the filesystem holding `directory` (its nearest
  // existing ancestor), bytes; infinity when it cannot be read.
  static double FreeDisk(const std::string& directory);
  // "1.5 GB", "820 kB", "3.2 PB" (decimal units).
  static std::string Bytes(double bytes);
  // Util::Error "<what> would need about <needed> of memory; this machine has <available>
  // available" with `hint` unless needed <= AvailableMemory().
  static void RequireMemory(double needed, const std::string& what, const std::string& hint);
  // The same for the free disk space of `directory`.
  static void RequireDisk(double needed, const std::string& directory, const std::string& what,
                          const std::string& hint);
};

} // namespace Util
