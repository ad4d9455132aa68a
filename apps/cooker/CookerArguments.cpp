#include "CookerArguments.hpp"

#include "CompactionCooker.hpp"

#include "GranOO/DEM/PeriodicBox.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <sstream>
#include <vector>

using Arguments = Util::CommandLine;

const std::map<std::string, int>& CookerFlags() {
  static const std::map<std::string, int> flags = {
      {"--length", 1},  {"--radius", 1},     {"--size", 3},     {"--count", 1},
      {"--dispersion", 1}, {"--method", 1},  {"--surface", 1},  {"--seed", 1},
      {"--density", 1}, {"--threads", 1},    {"--contact-tolerance", 1},
      {"--target-coordination", 1},          {"--periodic", 1}, {"--set", 1},
      {"--out", 1},     {"--json", 0},       {"--verbose", 0},  {"--help", 0},
      {"--counts", 1},  {"--steps", 1},      {"--repeats", 1}};
  return flags;
}

int CookerCount(const Arguments& a) {
  const double n = a.Number("--count");
  if (n > 0.) CompactionCooker::RequireMemory(n, a.Text("--count"));
  return static_cast<int>(a.Integer("--count", std::nullopt, 1, 2'000'000'000L));
}

CookOptions ParseCook(const std::string& shape, const Arguments& a) {
  CookOptions o;
  const std::vector<std::string> common = {"--count", "--dispersion", "--seed", "--density",
                                           "--threads", "--method", "--out", "--json",
                                           "--verbose", "--contact-tolerance", "--help", "--set",
                                           "--surface", "--target-coordination"};
  std::vector<std::string> allowed = common;
  if (shape == "cylinder") {
    o.shape = Container::Kind::Cylinder;
    allowed.insert(allowed.end(), {"--length", "--radius"});
    a.Allow(allowed, "cooker cylinder");
    o.length = a.Number("--length");
    o.radius = a.Number("--radius");
  } else {
    o.shape = Container::Kind::Box;
    allowed.insert(allowed.end(), {"--size", "--periodic"});
    a.Allow(allowed, "cooker box");
    o.size = Eigen::Vector3d(a.Number("--size", {}, 0), a.Number("--size", {}, 1), a.Number("--size", {}, 2));
    if (a.Has("--periodic")) {
      const auto axes = DEM::PeriodicBox::ParseAxes(a.Text("--periodic"));
      if (!axes || !(*axes)[0] && !(*axes)[1] && !(*axes)[2])
        throw Util::Error("--periodic '" + a.Text("--periodic") + "' does not name axes", {},
                          "the letters x, y and z, each once: --periodic xz");
      o.periodic = *axes;
    }
  }
  o.count = CookerCount(a);
  o.dispersion = a.Number("--dispersion", 0.25);
  const long seed = a.Integer("--seed", 1, 0, 1'000'000'000'000'000L);
  o.seed = static_cast<std::uint64_t>(seed);
  o.density = a.Number("--density", 2201.);
  o.contactTolerance = a.Number("--contact-tolerance", o.contactTolerance);
  if (a.Has("--target-coordination")) {
    o.parameters.stopCoordination = a.Number("--target-coordination");
    if (!(o.parameters.stopCoordination > 0. && o.parameters.stopCoordination < 12.))
      throw Util::Error("--target-coordination must be a number in (0, 12), got " +
                            a.Text("--target-coordination"),
                        {}, "the thesis's badly compacted samples stop at 5 (thesis §3.6.6); a "
                            "fully compacted sample reaches about 6");
  }
  const bool periodic = o.periodic[0] || o.periodic[1] || o.periodic[2];
  const std::string method = a.Text("--method", std::string(periodic ? "growth" : "dynamic"));
  if (method == "dynamic") o.method = CookOptions::Method::Dynamic;
  else if (method == "growth") o.method = CookOptions::Method::Growth;
  else throw Util::Error("unknown --method '" + method + "'", {}, "methods: dynamic, growth");
  if (o.parameters.stopCoordination > 0. && o.method != CookOptions::Method::Growth)
    throw Util::Error("--target-coordination needs --method growth", {},
                      "the radius growth fills the target's walls from the start, so it can "
                      "stop early and keep the shape; add --method growth");
  const std::string surface = a.Text("--surface", std::string(periodic ? "walls" : "cut"));
  if (surface == "cut") o.surface = CookOptions::Surface::Cut;
  else if (surface == "walls") o.surface = CookOptions::Surface::Walls;
  else throw Util::Error("unknown --surface '" + surface + "'", {}, "surfaces: cut, walls");
  o.verbose = a.Has("--verbose");
  // hidden: --set name=value,name=value (CompactionParameters, for studies)
  if (a.Has("--set")) {
    std::stringstream list(a.Text("--set"));
    for (std::string item; std::getline(list, item, ',');) {
      const auto eq = item.find('=');
      const auto value = eq == std::string::npos ? std::nullopt
                                                 : Util::StringConversion::ToDouble(item.substr(eq + 1));
      if (!value) throw Util::Error("--set: expected name=value, got '" + item + "'");
      o.parameters.Set(item.substr(0, eq), *value);
    }
  }
  return o;
}

