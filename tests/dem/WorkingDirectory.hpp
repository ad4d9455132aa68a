#pragma once

#include <filesystem>

// Makes `dir` the current directory until destroyed, then restores the previous one (also when
// a failed ASSERT leaves the test early), so that no test changes another's directory.
class WorkingDirectory {
public:
  explicit WorkingDirectory(const std::filesystem::path& dir)
      : previous_(std::filesystem::current_path()) {
    std::filesystem::current_path(dir);
  }
  ~WorkingDirectory() {
    std::error_code ignored;
    std::filesystem::current_path(previous_, ignored);
  }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

private:
  std::filesystem::path previous_;
};
