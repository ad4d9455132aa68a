#pragma once

#include "GranOO/DEM/StateRecord.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace Plugins {

// A text table in OutDir written a row at a time (sensor files, break logs). Every write is
// checked, and flushed at the end of each plugin Run: a full disk or a vanished folder stops
// the run with a Util::Error naming the file, and the rows already written stay. A restarted run continues the file from the
// size its checkpoint recorded (the rows written after the checkpoint are cut off), so that the
// file ends as the uninterrupted run's would.
class TableFile {
public:
  // Creates (or empties) the file at path and writes text, its header, flushed.
  void Create(const std::string& path, const std::string& text);
  void Write(const std::string& text);
  [[gnu::format(printf, 2, 3)]] void Print(const char* format, ...);
  // Sends what was written to the file system (so a reader, or a crash, sees whole rows).
  void Flush();
  // The size written so far, as state[name].
  void SaveSize(DEM::StateRecord& state, const std::string& name) const;
  // Continues the file at path from the size state[name] (Util::Error when the file is
  // missing or shorter: it was changed since the checkpoint).
  void Reopen(const std::string& path, const DEM::StateRecord& state, const std::string& name);

private:
  struct Closer {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  void Open(const std::string& path, const char* mode);
  void Fail(const char* action, int error) const;

  std::string path_;
  std::unique_ptr<std::FILE, Closer> file_;
  std::int64_t size_ = 0;
  std::string scratch_; // Print's text, kept to allocate once
};

} // namespace Plugins
