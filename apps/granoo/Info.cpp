#include "Commands.hpp"
#include "Output.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/SampleMetrics.hpp"
#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

namespace App {
namespace {

const char* const InfoUsage =
    "usage: granoo info FILE.gdd [--json]\n"
    "\n"
    "Summarises a .gdd sample: element, bond, broken-bond and contact counts (the contacts of\n"
    "the last detection, as saved), the element and bond sets with their sizes, the bounding\n"
    "box of the element spheres (centre +/- radius), the radius statistics, the time and the\n"
    "iteration, and the sample's quality figures (thesis §3.3, as `cooker` prints them):\n"
    "coordination 2 x intact bonds / spheres; the equivalent cylinder (sets xMin, xMax, radius;\n"
    "eqs 3.8-3.9) or box (sets xMin ... zMax) with the volume fraction over it and in its\n"
    "interior (two mean diameters from every face); the radius dispersion (eq 3.6); the\n"
    "anisotropy e of the bond directions on a 320-facet geodesic sphere (eq 3.7) and e_noise,\n"
    "its value for as many random directions.\n"
    "\n"
    "  --json   machine-readable output (one JSON object)\n"
    "  --help   prints this help\n";

struct Summary {
  std::size_t elements = 0, bonds = 0, brokenBonds = 0, contacts = 0, spheres = 0;
  std::map<std::string, std::size_t> elementSets, bondSets;
  Eigen::Vector3d min, max;
  double radiusMean = 0., radiusMin = 0., radiusMax = 0.;
  double time = 0.;
  long long iteration = 0;
  DEM::SampleMetrics metrics;
  DEM::PeriodicBox periodicity;
};

Summary Summarise(const DEM::DiscreteDomain& domain) {
  Summary s;
  s.elements = domain.ElementCount();
  s.bonds = domain.BondCount();
  s.brokenBonds = domain.BrokenBondCount();
  s.contacts = domain.ContactCount(); // those of the last detection, as saved
  s.elementSets[DEM::DiscreteDomain::GlobalSetId] = s.elements;
  for (const auto& [id, set] : domain.ElementSets()) s.elementSets[id] = set.Size();
  s.bondSets[DEM::DiscreteDomain::GlobalSetId] = s.bonds;
  for (const auto& [id, set] : domain.BondSets()) s.bondSets[id] = set.Size();

  const DEM::ElementArrays& e = domain.Elements();
  const double inf = std::numeric_limits<double>::infinity();
  s.min = Eigen::Vector3d::Constant(inf);
  s.max = Eigen::Vector3d::Constant(-inf);
  s.radiusMin = inf;
  s.radiusMax = -inf;
  double radiusSum = 0.;
  for (std::size_t i = 0; i < e.Size(); ++i) {
    if (e.shape[i] != DEM::ElementShape::Sphere) continue;
    const double r = e.radius[i];
    const Eigen::Vector3d p = e.position.Get(i);
    s.min = s.min.cwiseMin(p - Eigen::Vector3d::Constant(r));
    s.max = s.max.cwiseMax(p + Eigen::Vector3d::Constant(r));
    s.radiusMin = std::min(s.radiusMin, r);
    s.radiusMax = std::max(s.radiusMax, r);
    radiusSum += r;
    ++s.spheres;
  }
  if (s.spheres > 0) s.radiusMean = radiusSum / static_cast<double>(s.spheres);
  s.periodicity = domain.Periodicity();
  s.time = domain.time;
  s.iteration = static_cast<long long>(domain.iteration);
  s.metrics = DEM::SampleMetrics::Compute(domain);
  return s;
}

std::string JsonVector(const Eigen::Vector3d& v) {
  return "[" + JsonNumber(v.x()) + ", " + JsonNumber(v.y()) + ", " + JsonNumber(v.z()) + "]";
}

std::string JsonSizes(const std::map<std::string, std::size_t>& sizes) {
  std::string out = "{";
  bool first = true;
  for (const auto& [id, size] : sizes) {
    out += (first ? "" : ", ") + JsonString(id) + ": " + std::to_string(size);
    first = false;
  }
  return out + "}";
}

void PrintJson(const std::string& file, const Summary& s) {
  std::ostringstream out;
  out << "{\n"
      << "  \"file\": " << JsonString(file) << ",\n"
      << "  \"elements\": " << s.elements << ",\n"
      << "  \"bonds\": " << s.bonds << ",\n"
      << "  \"broken_bonds\": " << s.brokenBonds << ",\n"
      << "  \"contacts\": " << s.contacts << ",\n"
      << "  \"sets\": " << JsonSizes(s.elementSets) << ",\n"
      << "  \"bond_sets\": " << JsonSizes(s.bondSets) << ",\n";
  if (s.periodicity.Any())
    out << "  \"periodic\": {\"axes\": " << JsonString(s.periodicity.Axes())
        << ", \"lower\": " << JsonVector(s.periodicity.lower)
        << ", \"length\": " << JsonVector(s.periodicity.length) << "},\n";
  else
    out << "  \"periodic\": null,\n";
  if (s.spheres > 0) {
    out << "  \"bounding_box\": {\"min\": " << JsonVector(s.min) << ", \"max\": "
        << JsonVector(s.max) << "},\n"
        << "  \"radius\": {\"mean\": " << JsonNumber(s.radiusMean)
        << ", \"min\": " << JsonNumber(s.radiusMin) << ", \"max\": " << JsonNumber(s.radiusMax)
        << "},\n";
  } else {
    out << "  \"bounding_box\": null,\n  \"radius\": null,\n";
  }
  const DEM::SampleMetrics& m = s.metrics;
  out << "  \"coordination\": " << JsonNumber(m.coordination) << ",\n"
      << "  \"dispersion\": " << JsonNumber(m.dispersion) << ",\n"
      << "  \"shape\": " << JsonString(DEM::SampleMetrics::ShapeName(m.shape)) << ",\n";
  if (m.shape == DEM::SampleMetrics::Shape::Cylinder)
    out << "  \"equivalent\": {\"length\": " << JsonNumber(m.length) << ", \"radius\": "
        << JsonNumber(m.radius) << ", \"volume\": " << JsonNumber(m.volume) << "},\n";
  else if (m.shape == DEM::SampleMetrics::Shape::Box)
    out << "  \"equivalent\": {\"size\": " << JsonVector(m.size) << ", \"volume\": "
        << JsonNumber(m.volume) << "},\n";
  else
    out << "  \"equivalent\": null,\n";
  const bool shaped = m.shape != DEM::SampleMetrics::Shape::None;
  const bool interior = shaped && m.interiorVolume > 0.;
  const bool fabric = m.anisotropyContacts > 0;
  out << "  \"volume_fraction\": " << (shaped ? JsonNumber(m.volumeFraction) : "null") << ",\n"
      << "  \"interior_volume_fraction\": " << (interior ? JsonNumber(m.interiorVolumeFraction) : "null")
      << ",\n"
      << "  \"anisotropy\": " << (fabric ? JsonNumber(m.anisotropy) : "null") << ",\n"
      << "  \"anisotropy_noise\": " << (fabric ? JsonNumber(m.anisotropyNoise) : "null") << ",\n"
      << "  \"anisotropy_ratio\": "
      << (fabric ? JsonNumber(m.anisotropy / m.anisotropyNoise) : "null") << ",\n";
  out << "  \"time\": " << JsonNumber(s.time) << ",\n"
      << "  \"iteration\": " << s.iteration << "\n}\n";
  std::cout << out.str();
}

// Six significant digits: the quality figures are statistics, not state.
std::string Short(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string TextVector(const Eigen::Vector3d& v) {
  return "(" + NumberText(v.x()) + ", " + NumberText(v.y()) + ", " + NumberText(v.z()) + ")";
}

void PrintText(const std::string& file, const Summary& s) {
  std::ostringstream out;
  out << "file:         " << file << "\n"
      << "elements:     " << s.elements << "\n"
      << "bonds:        " << s.bonds << " (" << s.brokenBonds << " broken)\n"
      << "contacts:     " << s.contacts << "\n"
      << "time:         " << NumberText(s.time) << " s\n"
      << "iteration:    " << s.iteration << "\n";
  if (s.periodicity.Any())
    out << "periodic:     " << s.periodicity.Axes() << ", cell from "
        << TextVector(s.periodicity.lower) << ", periods " << TextVector(s.periodicity.length)
        << " m (0: aperiodic axis)\n";
  if (s.spheres > 0) {
    out << "bounding box: " << TextVector(s.min) << " to " << TextVector(s.max) << " m\n"
        << "radius:       mean " << NumberText(s.radiusMean) << ", min "
        << NumberText(s.radiusMin) << ", max " << NumberText(s.radiusMax) << " m\n";
  } else {
    out << "bounding box: none (no sphere)\n";
  }
  const DEM::SampleMetrics& m = s.metrics;
  out << "coordination: " << Short(m.coordination) << " (2 x intact bonds / spheres)\n";
  if (s.spheres > 0) out << "dispersion:   " << Short(m.dispersion) << " ((max - min) / mean radius)\n";
  if (m.shape == DEM::SampleMetrics::Shape::Cylinder)
    out << "equivalent:   cylinder, length " << Short(m.length) << " m, radius "
        << Short(m.radius) << " m (eqs 3.8-3.9)\n";
  else if (m.shape == DEM::SampleMetrics::Shape::Box)
    out << "equivalent:   box " << "(" + Short(m.size.x()) + ", " + Short(m.size.y()) + ", " + Short(m.size.z()) + ")" << " m\n";
  else
    out << "equivalent:   none (no xMin/xMax/radius or xMin...zMax sets)\n";
  if (m.shape != DEM::SampleMetrics::Shape::None) {
    out << "volume fraction: " << Short(m.volumeFraction) << ", interior "
        << (m.interiorVolume > 0. ? Short(m.interiorVolumeFraction) : std::string("n/a"))
        << " (two mean diameters from the faces)\n";
  }
  if (m.anisotropyContacts > 0)
    out << "anisotropy:   e " << Short(m.anisotropy) << ", e_noise "
        << Short(m.anisotropyNoise) << ", e/e_noise "
        << Short(m.anisotropy / m.anisotropyNoise) << " (" << m.anisotropyContacts
        << " bond directions, 320-facet geodesic sphere)\n";
  std::size_t width = 0;
  for (const auto* sets : {&s.elementSets, &s.bondSets})
    for (const auto& [id, size] : *sets) width = std::max(width, id.size());
  out << "element sets:\n";
  for (const auto& [id, size] : s.elementSets)
    out << "  " << id << std::string(width - id.size() + 2, ' ') << size << "\n";
  out << "bond sets:\n";
  for (const auto& [id, size] : s.bondSets)
    out << "  " << id << std::string(width - id.size() + 2, ' ') << size << "\n";
  std::cout << out.str();
}

} // namespace

int InfoCommand(const std::vector<std::string>& arguments) {
  const Util::CommandLine a = ParseArguments("info", arguments, {{"--json", 0}}, 1);
  if (a.Has("--help") || a.Has("-h")) {
    std::cout << InfoUsage;
    return 0;
  }
  if (a.Positionals().empty())
    throw Util::Error("no sample file given", {}, "usage: granoo info FILE.gdd [--json]");
  const std::string& file = a.Positionals().front();
  const bool json = a.Has("--json");
  const Summary summary = Summarise(DEM::DomainFile::Load(file));
  if (json) PrintJson(file, summary);
  else PrintText(file, summary);
  return 0;
}

} // namespace App
