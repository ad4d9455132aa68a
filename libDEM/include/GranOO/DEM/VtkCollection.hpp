#pragma once

#include "GranOO/DEM/StateRecord.hpp"

#include <string>
#include <utility>
#include <vector>

namespace DEM {

// A ParaView collection (.pvd) of .vtu frames over time. Each Add rewrites the whole file
// atomically, so a reader always sees a complete collection of the frames written so far.
// Frame paths are stored relative to the collection's folder (they are written next to it).
class VtkCollection {
public:
  explicit VtkCollection(std::string path) : path_(std::move(path)) {}
  // Appends the frame `file` (a path in the collection's folder, or just a name) at `time`.
  void Add(double time, const std::string& file);
  const std::string& Path() const { return path_; }
  // Checkpoint and restart: the frames so far as state[name.times], state[name.files]; Restore
  // takes them back and rewrites the collection (forgetting frames added after the checkpoint).
  void SaveState(StateRecord& state, const std::string& name) const;
  void Restore(const StateRecord& state, const std::string& name);

private:
  void Write() const;

  std::string path_;
  std::vector<std::pair<double, std::string>> frames_;
};

} // namespace DEM
