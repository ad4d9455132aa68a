#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/StateRecord.hpp"

#include <string>

namespace DEM {

// .gdd files (thesis §2.4.2): a versioned Boost.Serialization archive of the full state of a
// DiscreteDomain (elements, bonds with parameters and broken state, named sets, clock, units),
// binary or text, optionally gzip-compressed. Writes are atomic (temporary file + rename);
// loading detects the encoding and the compression, checks the header (and a binary file's
// CRC-32) and reports truncated, damaged or foreign files as Util::Error naming the file.
class DomainFile {
public:
  enum class Compression { None, Gzip };
  // Binary: the values' own bytes, read back by builds on machines of the same kind
  // (little-endian, IEEE-754, the same Boost archive header); Text: readable and portable,
  // about five times larger and slower.
  enum class Encoding { Binary, Text };
  static constexpr unsigned CurrentVersion = 7;

  // runState: the records of a checkpoint (ComputeProblem), written after the sets; a sample
  // has none. Load fills *runState when given (empty for a plain sample).
  static void Save(const DiscreteDomain& domain, const std::string& path,
                   Compression compression = Compression::None,
                   const RunState* runState = nullptr, Encoding encoding = Encoding::Binary);
  static DiscreteDomain Load(const std::string& path, RunState* runState = nullptr);
  // Now: the file of the domain as it is; Running: of the domain once it runs (its per-element
  // and per-bond arrays no longer uniform, as a sample's velocities are), to plan disk space.
  enum class Estimate { Now, Running };
  // The size of the uncompressed file Save would write, bytes: Now in binary, exact (without run
  // state); in text, within a few percent (a double takes 25 characters, an integer its digits).
  static double EstimatedSize(const DiscreteDomain& domain, Encoding encoding = Encoding::Binary,
                              Estimate estimate = Estimate::Now);
};

} // namespace DEM
