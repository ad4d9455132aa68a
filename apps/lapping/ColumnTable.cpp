#include "ColumnTable.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace Lapping {

namespace {

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, '\t');) fields.push_back(f);
  return fields;
}

} // namespace

ColumnTable ColumnTable::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Util::Error("cannot read '" + path + "'", {}, "did the run finish?");
  ColumnTable t;
  t.path_ = path;
  std::string line;
  if (!std::getline(in, line)) throw Util::Error("'" + path + "' is empty");
  t.names_ = Fields(line);
  t.columns_.assign(t.names_.size(), {});
  for (long row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = Fields(line);
    if (fields.size() != t.names_.size())
      throw Util::Error("'" + path + "' line " + std::to_string(row) + ": " +
                        std::to_string(fields.size()) + " fields, the header has " +
                        std::to_string(t.names_.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(fields[c].c_str(), &end);
      if (end == fields[c].c_str() || *end != '\0')
        throw Util::Error("'" + path + "' line " + std::to_string(row) + ": '" + fields[c] +
                          "' is not a number");
      t.columns_[c].push_back(v);
    }
  }
  return t;
}

bool ColumnTable::Has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& ColumnTable::Column(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    std::string known;
    for (const std::string& n : names_) known += (known.empty() ? "" : ", ") + n;
    throw Util::Error("'" + path_ + "' has no column '" + name + "'", {}, "its columns: " + known);
  }
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

} // namespace Lapping
