#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace DEM {

// What one plugin needs, besides the domain, to go on after a restart (PlugIn::SaveState and
// PlugIn::Restore): named arrays of doubles and integers and named texts, kept by a checkpoint
// .gdd file bit for bit. Reading a name that was not written is a Util::Error naming it (a
// checkpoint written by another build or for another input).
class StateRecord {
public:
  void Put(const std::string& name, std::vector<double> values);
  void Put(const std::string& name, std::vector<std::int64_t> values);
  void Put(const std::string& name, double value) { Put(name, std::vector<double>{value}); }
  void PutInteger(const std::string& name, std::int64_t value) {
    Put(name, std::vector<std::int64_t>{value});
  }
  void PutText(const std::string& name, std::string text);

  const std::vector<double>& Doubles(const std::string& name) const;
  const std::vector<std::int64_t>& Integers(const std::string& name) const;
  double Double(const std::string& name) const;
  std::int64_t Integer(const std::string& name) const;
  const std::string& Text(const std::string& name) const;
  bool Empty() const { return doubles.empty() && integers.empty() && texts.empty(); }

  std::map<std::string, std::vector<double>> doubles;
  std::map<std::string, std::vector<std::int64_t>> integers;
  std::map<std::string, std::string> texts;
};

// The records of a run, by the key of their owner (ComputeProblem: "Processing.2.WriteSensors").
using RunState = std::map<std::string, StateRecord>;

} // namespace DEM
