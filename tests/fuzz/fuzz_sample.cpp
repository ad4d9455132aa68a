// libFuzzer target: the .gdd loader (DEM::DomainFile::Load), text and binary, plain and gzip.
// An input that starts with 'Z' is gzip-compressed (the rest of it) before it is loaded, so
// that mutations of the text also reach the loader through the decompressor; gzip files in the
// corpus reach it as they are. A binary input (first line "... binary") gets its CRC-32
// trailer made good first, so that mutations reach the decoder behind the checksum (the
// checksum itself is tested by tests/dem). A file that loads must save and load again, in
// both encodings (the same checks both ways).
#include "FuzzWorkspace.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Plugins/StandardPlugIns.hpp"

#include <boost/crc.hpp>
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>

#include <exception>
#include <string>

namespace {

// A binary .gdd's last four bytes: the CRC-32 of the others (DomainFile.cpp).
std::string WithGoodChecksum(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t newline = bytes.find('\n');
  const std::string binary = " binary";
  if (newline == std::string::npos || newline < binary.size() || bytes.size() < newline + 5 ||
      bytes.compare(newline - binary.size(), binary.size(), binary) != 0)
    return bytes;
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size() - 4);
  for (int k = 0; k < 4; ++k)
    bytes[bytes.size() - 4 + k] = static_cast<char>(crc.checksum() >> (8 * k) & 0xffu);
  return bytes;
}

std::string Gzip(const std::uint8_t* data, std::size_t size) {
  namespace io = boost::iostreams;
  std::string out;
  io::filtering_ostream stream;
  stream.push(io::gzip_compressor());
  stream.push(io::back_inserter(out));
  stream.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  stream.reset();
  return out;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (Plugins::StandardPlugInNames().empty()) std::abort(); // the bond laws a file may name
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool zipped = size > 0 && data[0] == 'Z';
  const std::string plain = zipped ? WithGoodChecksum(data + 1, size - 1)
                                   : WithGoodChecksum(data, size);
  const std::string bytes =
      zipped ? Gzip(reinterpret_cast<const std::uint8_t*>(plain.data()), plain.size()) : plain;
  const std::string path = Fuzz::WriteFile(
      "sample.gdd", reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  DEM::DiscreteDomain domain;
  DEM::RunState state;
  try {
    domain = DEM::DomainFile::Load(path, &state);
  } catch (const std::exception&) {
    return 0; // refused, as it should be
  }
  const std::string again = Fuzz::Workspace() + "/again.gdd";
  for (auto encoding : {DEM::DomainFile::Encoding::Binary, DEM::DomainFile::Encoding::Text}) {
    DEM::DomainFile::Save(domain, again, DEM::DomainFile::Compression::None, &state, encoding);
    (void)DEM::DomainFile::Load(again);
  }
  return 0;
}
