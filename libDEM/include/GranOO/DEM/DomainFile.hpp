#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/StateRecord.hpp"

#include <string>

namespace DEM {

// .gdd files (thesis §2.4.2): a versioned Boost.Serialization text archive of the full state of a
// DiscreteDomain (elements, bonds with parameters and broken state, named sets, clock, units),
// optionally gzip-compressed. Writes are atomic (temporary file + rename); loading detects
// compression, checks the header and reports truncated or foreign files as Util::Error naming
// the file.
class DomainFile {
public:
  enum class Compression { None, Gzip };
  static constexpr unsigned CurrentVersion = 6;

  // runState: the records of a checkpoint (ComputeProblem), written after the sets; a sample
  // has none. Load fills *runState when given (empty for a plain sample).
  static void Save(const DiscreteDomain& domain, const std::string& path,
                   Compression compression = Compression::None,
                   const RunState* runState = nullptr);
  static DiscreteDomain Load(const std::string& path, RunState* runState = nullptr);
  // The size of the uncompressed file Save would write, within a few percent (every array
  // counted; a double takes 25 characters, an integer its digits), bytes.
  static double EstimatedSize(const DiscreteDomain& domain);
};

} // namespace DEM
