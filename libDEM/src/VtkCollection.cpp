#include "GranOO/DEM/VtkCollection.hpp"

#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <cstdio>

namespace DEM {

void VtkCollection::Add(double time, const std::string& file) {
  const auto slash = file.find_last_of('/');
  frames_.emplace_back(time, slash == std::string::npos ? file : file.substr(slash + 1));
  Write();
}

void VtkCollection::SaveState(StateRecord& state, const std::string& name) const {
  std::vector<double> times;
  std::string files;
  for (const auto& [t, file] : frames_) {
    times.push_back(t);
    files += file + '\n';
  }
  state.Put(name + ".times", std::move(times));
  state.PutText(name + ".files", std::move(files));
}

void VtkCollection::Restore(const StateRecord& state, const std::string& name) {
  const std::vector<double>& times = state.Doubles(name + ".times");
  const std::string& files = state.Text(name + ".files");
  frames_.clear();
  std::size_t start = 0;
  for (double t : times) {
    const std::size_t end = files.find('\n', start);
    if (end == std::string::npos)
      throw Util::Error("the saved collection '" + name + "' lists fewer files than times");
    frames_.emplace_back(t, files.substr(start, end - start));
    start = end + 1;
  }
  Write();
}

void VtkCollection::Write() const {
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
