// cooker: builds bonded samples (.gdd). Subcommands:
//   cooker chain --count N --radius R [--density RHO] --out F.gdd
//   cooker lattice cylinder --length L --radius R --count N [--density RHO] --out F.gdd
//   cooker lattice box --size LX LY LZ --count N [--density RHO] --out F.gdd
#include "LatticeCooker.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

const char* Usage =
    "usage:\n"
    "  cooker chain --count N --radius R [--density RHO] --out FILE.gdd [--json]\n"
    "  cooker lattice cylinder --length L --radius R --count N [--density RHO] --out FILE.gdd [--json]\n"
    "  cooker lattice box --size LX LY LZ --count N [--density RHO] --out FILE.gdd [--json]\n"
    "\n"
    "Builds a bonded sample: every pair of touching elements is tied by a plain bond (give it a\n"
    "law with the ConvertBondToBeam plugin). Lengths in m, density in kg/m^3 (default 2201).\n"
    "chain: N spheres along x, centres 2R apart from the origin; sets xMin, xMax.\n"
    "lattice: a face-centred cubic packing cut to a cylinder (axis x, centred on the origin;\n"
    "sets xMin, xMax, radius) or a box (centred; sets xMin, xMax, yMin, yMax, zMin, zMax), with\n"
    "the sphere radius chosen so that the shape holds about N elements.\n";

// Flags with their values: "--size" takes 3, "--json" none, others 1.
struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> flags;

  static Arguments Parse(int argc, char* argv[], int from) {
    Arguments a;
    for (int i = from; i < argc; ++i) {
      const std::string word = argv[i];
      if (word.rfind("--", 0) != 0) {
        a.positional.push_back(word);
        continue;
      }
      const int values = word == "--size" ? 3 : (word == "--json" || word == "--help") ? 0 : 1;
      if (i + values >= argc)
        throw Util::Error("option " + word + " needs " + std::to_string(values) + " value(s)", {},
                          "run 'cooker --help'");
      std::vector<std::string>& v = a.flags[word];
      for (int k = 0; k < values; ++k) v.push_back(argv[++i]);
    }
    return a;
  }

  bool Has(const std::string& flag) const { return flags.count(flag) > 0; }

  std::string Text(const std::string& flag) const {
    auto it = flags.find(flag);
    if (it == flags.end())
      throw Util::Error("missing option " + flag, {}, "run 'cooker --help'");
    return it->second.at(0);
  }

  double Number(const std::string& flag, std::optional<double> fallback = {}, int index = 0) const {
    auto it = flags.find(flag);
    if (it == flags.end()) {
      if (fallback) return *fallback;
      throw Util::Error("missing option " + flag, {}, "run 'cooker --help'");
    }
    const auto value = Util::StringConversion::ToDouble(it->second.at(index));
    if (!value) throw Util::Error("option " + flag + ": '" + it->second.at(index) + "' is not a number");
    return *value;
  }

  int Count() const {
    const double n = Number("--count");
    if (n != static_cast<int>(n)) throw Util::Error("--count must be an integer");
    return static_cast<int>(n);
  }

  void Allow(const std::vector<std::string>& allowed) const {
    for (const auto& [flag, values] : flags)
      if (std::find(allowed.begin(), allowed.end(), flag) == allowed.end())
        throw Util::Error("unknown option " + flag, {}, "run 'cooker --help'");
  }
};

DEM::DiscreteDomain Cook(const std::string& command, const Arguments& a) {
  const double density = a.Number("--density", 2201.);
  if (command == "chain") {
    a.Allow({"--count", "--radius", "--density", "--out", "--json"});
    return LatticeCooker::Chain(a.Count(), a.Number("--radius"), density);
  }
  if (command != "lattice")
    throw Util::Error("unknown command '" + command + "'", {}, "commands: chain, lattice");
  if (a.positional.size() != 1)
    throw Util::Error("lattice needs a shape: cylinder or box", {}, "run 'cooker --help'");
  const std::string& shape = a.positional[0];
  if (shape == "cylinder") {
    a.Allow({"--length", "--radius", "--count", "--density", "--out", "--json"});
    return LatticeCooker::Cylinder(a.Number("--length"), a.Number("--radius"), a.Count(), density);
  }
  if (shape == "box") {
    a.Allow({"--size", "--count", "--density", "--out", "--json"});
    const Eigen::Vector3d size(a.Number("--size", {}, 0), a.Number("--size", {}, 1),
                               a.Number("--size", {}, 2));
    return LatticeCooker::Box(size, a.Count(), density);
  }
  throw Util::Error("unknown shape '" + shape + "'", {}, "shapes: cylinder, box");
}

void Report(const DEM::DiscreteDomain& d, const std::string& out, bool json) {
  const double n = static_cast<double>(d.ElementCount());
  const double coordination = 2. * static_cast<double>(d.BondCount()) / n;
  if (json) {
    std::printf("{\"elements\": %zu, \"bonds\": %zu, \"coordination\": %.6g, \"file\": \"%s\"}\n",
                d.ElementCount(), d.BondCount(), coordination, out.c_str());
    return;
  }
  std::printf("cooker: %zu elements, %zu bonds, coordination %.3f -> %s\n", d.ElementCount(),
              d.BondCount(), coordination, out.c_str());
  for (const auto& [id, set] : d.ElementSets()) std::printf("  set %-8s %zu elements\n", id.c_str(), set.Size());
}

} // namespace

int main(int argc, char* argv[]) {
  try {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
      std::cout << Usage;
      return argc < 2 ? 1 : 0;
    }
    const std::string command = argv[1];
    const Arguments a = Arguments::Parse(argc, argv, 2);
    if (a.Has("--help")) {
      std::cout << Usage;
      return 0;
    }
    const std::string out = a.Text("--out");
    const DEM::DiscreteDomain domain = Cook(command, a);
    DEM::DomainFile::Save(domain, out);
    Report(domain, out, a.Has("--json"));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "cooker: error: " << e.what() << '\n';
    return 1;
  }
}
