#include "GranOO/DEM/VtkCollection.hpp"

#include "GranOO/Util/AtomicFile.hpp"

#include <cstdio>

namespace DEM {

void VtkCollection::Add(double time, const std::string& file) {
  const auto slash = file.find_last_of('/');
  frames_.emplace_back(time, slash == std::string::npos ? file : file.substr(slash + 1));
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                    "byte_order=\"LittleEndian\">\n  <Collection>\n";
  char text[64];
  for (const auto& [t, name] : frames_) {
    std::snprintf(text, sizeof text, "%.17g", t);
    xml += "    <DataSet timestep=\"" + std::string(text) + "\" group=\"\" part=\"0\" file=\"" +
           name + "\"/>\n";
  }
  xml += "  </Collection>\n</VTKFile>\n";
  Util::WriteFileAtomically(path_, xml, false);
}

} // namespace DEM
