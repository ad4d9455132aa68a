#pragma once

#include <string>
#include <vector>

namespace Lapping {

// A tab-separated file of numbers with a header row (Sensors.txt, Damage.txt): its columns by
// header name. "nan" reads as NaN.
class ColumnTable {
public:
  // Util::Error naming the file for a missing file, a row of the wrong width or a field that
  // is not a number.
  static ColumnTable Read(const std::string& path);

  std::size_t Rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  bool Has(const std::string& name) const;
  // Util::Error naming the file and listing the columns when there is no such column.
  const std::vector<double>& Column(const std::string& name) const;

private:
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

} // namespace Lapping
