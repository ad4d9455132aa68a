// libFuzzer target: the .gdd loader (DEM::DomainFile::Load), plain and gzip. An input that
// starts with 'Z' is gzip-compressed (the rest of it) before it is loaded, so that mutations
// of the text also reach the loader through the decompressor; gzip files in the corpus reach
// it as they are. A file that loads must save and load again (the same checks both ways).
#include "FuzzWorkspace.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Plugins/StandardPlugIns.hpp"

#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>

#include <exception>

namespace {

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
  std::string path;
  if (size > 0 && data[0] == 'Z') {
    const std::string packed = Gzip(data + 1, size - 1);
    path = Fuzz::WriteFile("sample.gdd",
                           reinterpret_cast<const std::uint8_t*>(packed.data()), packed.size());
  } else {
    path = Fuzz::WriteFile("sample.gdd", data, size);
  }
  DEM::DiscreteDomain domain;
  DEM::RunState state;
  try {
    domain = DEM::DomainFile::Load(path, &state);
  } catch (const std::exception&) {
    return 0; // refused, as it should be
  }
  const std::string again = Fuzz::Workspace() + "/again.gdd";
  DEM::DomainFile::Save(domain, again, DEM::DomainFile::Compression::None, &state);
  (void)DEM::DomainFile::Load(again);
  return 0;
}
