#pragma once

#include <string>
#include <vector>

namespace Plugins {

// The canonical names of the plugins of the standard library (libGranOOPlugins). The plugins
// register themselves in DEM::PlugInFactory when the library is loaded; calling this from a
// program also guarantees that the linker keeps the library (e.g. with --as-needed).
std::vector<std::string> StandardPlugInNames();

} // namespace Plugins
