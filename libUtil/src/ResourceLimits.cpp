#include "GranOO/Util/ResourceLimits.hpp"

#include "GranOO/Util/Error.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

namespace Util {

double ResourceLimits::AvailableMemory() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kilobytes = 0.;
  std::string unit;
  while (meminfo >> key >> kilobytes >> unit)
    if (key == "MemAvailable:") return 1024. * kilobytes;
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && size > 0) return static_cast<double>(pages) * static_cast<double>(size);
  return std::numeric_limits<double>::infinity();
}

double ResourceLimits::FreeDisk(const std::string& directory) {
  std::filesystem::path path = std::filesystem::absolute(directory);
  std::error_code ignored;
  while (!std::filesystem::exists(path, ignored) && path.has_parent_path() &&
         path != path.parent_path())
    path = path.parent_path();
  struct statvfs fs;
  if (statvfs(path.c_str(), &fs) != 0) return std::numeric_limits<double>::infinity();
  return static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
}

std::string ResourceLimits::Bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB", "ZB", "YB"};
  int k = 0;
  while (std::abs(bytes) >= 1000. && k < 8) bytes /= 1000., ++k;
  char text[32];
  std::snprintf(text, sizeof text, k == 0 ? "%.0f %s" : "%.3g %s", bytes, units[k]);
  return text;
}

void ResourceLimits::RequireMemory(double needed, const std::string& what,
                                   const std::string& hint) {
  const double available = AvailableMemory();
  if (needed <= available) return;
  throw Error(what + " would need about " + Bytes(needed) + " of memory; this machine has " +
                  Bytes(available) + " available",
              {}, hint);
}

void ResourceLimits::RequireDisk(double needed, const std::string& directory,
                                 const std::string& what, const std::string& hint) {
  const double available = FreeDisk(directory);
  if (needed <= available) return;
  throw Error(what + " would write about " + Bytes(needed) + " to '" + directory +
                  "', whose filesystem has " + Bytes(available) + " free",
              {}, hint);
}

} // namespace Util
