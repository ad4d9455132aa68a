// A small file system of the test's own (tmpfs), for the disk-full and read-only cases that
// permissions cannot produce for root. Mounting needs the right to (root): Mounted() says
// whether it worked, and the tests that need it skip otherwise.
#pragma once

#include <filesystem>

#include <sys/mount.h>

class SmallFileSystem {
public:
  SmallFileSystem(const std::filesystem::path& where, const char* options) : where_(where) {
    std::filesystem::create_directories(where);
    mounted_ = ::mount("tmpfs", where.c_str(), "tmpfs", 0, options) == 0;
  }
  ~SmallFileSystem() {
    if (mounted_) ::umount2(where_.c_str(), MNT_DETACH);
  }
  SmallFileSystem(const SmallFileSystem&) = delete;
  SmallFileSystem& operator=(const SmallFileSystem&) = delete;

  bool Mounted() const { return mounted_; }
  // Remounts it read-only, keeping its files; true when that worked.
  bool MakeReadOnly() const {
    return ::mount(nullptr, where_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }

private:
  std::filesystem::path where_;
  bool mounted_ = false;
};
