// cooker: builds bonded samples (.gdd). Subcommands:
//   cooker cylinder --length L --radius R --count N [options] --out F.gdd     (compacted)
//   cooker box --size LX LY LZ --count N [options] --out F.gdd                (compacted)
//   cooker chain --count N --radius R [--density RHO] --out F.gdd
//   cooker lattice cylinder|box ...                                           (FCC, no compaction)
//   cooker bench-detection [--counts N1,N2,...] [--steps S] [--threads T]    (hidden)
#include "CompactionCooker.hpp"
#include "CookerArguments.hpp"
#include "DetectionBenchmark.hpp"
#include "LatticeCooker.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/PeriodicBox.hpp"
#include "GranOO/DEM/SampleMetrics.hpp"
#include "GranOO/Util/CommandLine.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/Json.hpp"
#include "GranOO/Util/StringConversion.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

const char* Usage =
    "usage:\n"
    "  cooker cylinder --length L --radius R --count N [options] --out FILE.gdd\n"
    "  cooker box --size LX LY LZ --count N [options] --out FILE.gdd\n"
    "  cooker chain --count N --radius R [--density RHO] --out FILE.gdd [--json]\n"
    "  cooker lattice cylinder --length L --radius R --count N [--density RHO] --out FILE.gdd [--json]\n"
    "  cooker lattice box --size LX LY LZ --count N [--density RHO] --out FILE.gdd [--json]\n"
    "\n"
    "cylinder, box: a compacted random sample of N elements (thesis §3.3) filling the shape:\n"
    "a cylinder of axis x centred on the origin (length L along x, radius R), or a box centred\n"
    "on the origin. Radii follow a uniform law of dispersion chi = (Rmax - Rmin) / mean R\n"
    "(eq 3.6).\n"
    "Every contact (gap below the contact tolerance) gets a plain bond (give it a law with the\n"
    "ConvertBondToBeam plugin). Face sets: xMin, xMax and radius (cylinder) or xMin, xMax, yMin,\n"
    "yMax, zMin, zMax (box), the outer layer of elements at each face.\n"
    "Options:\n"
    "  --dispersion CHI        radius dispersion, in [0, 1] (default 0.25)\n"
    "  --method dynamic|growth dynamic (default): the thesis's compaction, a pressure wall and a\n"
    "                          sinusoidal shear wall on a grid of elements between repulsive\n"
    "                          walls; growth: radius inflation inside fixed walls\n"
    "  --surface cut|walls     cut (default): compacted in walls 1.5 mean radii larger, then the\n"
    "                          shape is cut out (the layer that flat walls order is dropped);\n"
    "                          walls: the walls are the shape's faces (flat faces)\n"
    "  --seed S                random seed, an integer >= 0 (default 1): the same seed and\n"
    "                          options give the same file, whatever the thread count\n"
    "  --density RHO           kg/m^3 (default 2201)\n"
    "  --threads T             OpenMP threads (default: all cores)\n"
    "  --contact-tolerance T   bond the pairs whose gap is below T mean radii (default 0.01)\n"
    "  --target-coordination C stop the compaction as soon as the contact coordination\n"
    "                          reaches C, in (0, 12), unstabilised: the badly compacted\n"
    "                          samples of thesis §3.6.6 (C = 5); needs --method growth\n"
    "  --periodic AXES         box: periodic along AXES (e.g. xz): compacted by growth\n"
    "                          (the default then) between walls on the other axes only, bonded\n"
    "                          across the periodic faces, no face sets across them; the .gdd\n"
    "                          keeps the periodic box\n"
    "  --json                  print the metrics as one JSON object on stdout\n"
    "  --verbose               print the compaction's progress on stderr\n"
    "Printed at the end: element and bond counts, coordination 2 bonds / elements, volume\n"
    "fraction over the equivalent shape (eqs 3.8-3.9) and in its interior (two mean diameters\n"
    "from every face), radius statistics, anisotropy e (eq 3.7, 320-facet geodesic sphere)\n"
    "against e_noise (its value for as many random directions), steps and seconds.\n"
    "apps/cooker/README.md gives the method and its parameters.\n"
    "\n"
    "chain: N spheres along x, centres 2R apart from the origin; sets xMin, xMax.\n"
    "lattice: a face-centred cubic packing cut to the shape (no compaction; an ordered packing).\n"
    "Lengths in m, density in kg/m^3.\n";

using Arguments = Util::CommandLine;
using Util::Json;

// Without --threads, OpenMP's default (all cores); --threads T asks for exactly T.
void SetThreads(const Arguments& a) {
  if (!a.Has("--threads")) return;
  const int t = a.Threads(1);
#ifdef _OPENMP
  omp_set_num_threads(t);
#else
  (void)t;
#endif
}

int Threads() {
#ifdef _OPENMP
  int n = 1;
#pragma omp parallel
  {
#pragma omp single
    n = omp_get_num_threads();
  }
  return n;
#else
  return 1;
#endif
}

// --- compacted samples

void ReportMetrics(const DEM::SampleMetrics& m, const std::string& out) {
  std::printf("  elements %zu, bonds %zu, coordination %.3f\n", m.elements, m.bonds, m.coordination);
  std::printf("  radius: mean %.6g m, min %.6g, max %.6g, dispersion %.4f\n", m.radiusMean,
              m.radiusMin, m.radiusMax, m.dispersion);
  if (m.shape == DEM::SampleMetrics::Shape::Cylinder)
    std::printf("  equivalent cylinder (eqs 3.8-3.9): length %.6g m, radius %.6g m\n", m.length, m.radius);
  else if (m.shape == DEM::SampleMetrics::Shape::Box)
    std::printf("  equivalent box: %.6g x %.6g x %.6g m\n", m.size.x(), m.size.y(), m.size.z());
  std::printf("  volume fraction %.4f, interior %.4f (2 mean diameters from the faces)\n",
              m.volumeFraction, m.interiorVolumeFraction);
  std::printf("  anisotropy e %.4g, e_noise %.4g, e/e_noise %.3f (%zu contact directions)\n",
              m.anisotropy, m.anisotropyNoise,
              m.anisotropyNoise > 0. ? m.anisotropy / m.anisotropyNoise : 0., m.anisotropyContacts);
  std::printf("  -> %s\n", out.c_str());
}

int CookCommand(const std::string& shape, const Arguments& a) {
  const CookOptions o = ParseCook(shape, a);
  const std::string out = a.Text("--out");
  SetThreads(a);
  const auto start = std::chrono::steady_clock::now();
  const CompactionCooker::Result r = CompactionCooker::Cook(o);
  DEM::DomainFile::Save(r.domain, out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const DEM::SampleMetrics m = DEM::SampleMetrics::Compute(r.domain);
  const CompactionOutcome& c = r.outcome;
  const char* method = o.method == CookOptions::Method::Dynamic ? "dynamic" : "growth";
  const double ratio = m.anisotropyNoise > 0. ? m.anisotropy / m.anisotropyNoise : 0.;
  if (a.Has("--json")) {
    std::ostringstream j;
    j << "{\"file\": " << Json::String(out) << ", \"shape\": \"" << shape << "\", \"method\": \""
      << method << "\", \"surface\": \"" << (o.surface == CookOptions::Surface::Cut ? "cut" : "walls")
      << "\", \"seed\": " << o.seed << ", \"threads\": " << Threads()
      << ", \"requested_count\": " << o.count << ", \"requested_dispersion\": " << Json::Number(o.dispersion)
      << ",\n \"elements\": " << m.elements << ", \"bonds\": " << m.bonds
      << ", \"coordination\": " << Json::Number(m.coordination)
      << ", \"volume_fraction\": " << Json::Number(m.volumeFraction)
      << ", \"interior_volume_fraction\": " << Json::Number(m.interiorVolumeFraction)
      << ", \"anisotropy\": " << Json::Number(m.anisotropy)
      << ", \"anisotropy_noise\": " << Json::Number(m.anisotropyNoise)
      << ", \"anisotropy_ratio\": " << Json::Number(ratio)
      << ",\n \"radius\": {\"mean\": " << Json::Number(m.radiusMean) << ", \"min\": " << Json::Number(m.radiusMin)
      << ", \"max\": " << Json::Number(m.radiusMax) << ", \"dispersion\": " << Json::Number(m.dispersion) << "}";
    if (m.shape == DEM::SampleMetrics::Shape::Cylinder)
      j << ", \"equivalent\": {\"length\": " << Json::Number(m.length) << ", \"radius\": " << Json::Number(m.radius)
        << ", \"volume\": " << Json::Number(m.volume) << "}";
    else
      j << ", \"equivalent\": {\"size\": [" << Json::Number(m.size.x()) << ", " << Json::Number(m.size.y()) << ", "
        << Json::Number(m.size.z()) << "], \"volume\": " << Json::Number(m.volume) << "}";
    j << ", \"target_volume\": "
      << Json::Number(o.shape == Container::Kind::Cylinder ? M_PI * o.radius * o.radius * o.length : o.size.prod())
      << ", \"contact_tolerance\": " << Json::Number(o.contactTolerance)
      << ",\n \"sets\": {";
    bool first = true;
    for (const auto& [id, set] : r.domain.ElementSets()) {
      j << (first ? "" : ", ") << Json::String(id) << ": " << set.Size();
      first = false;
    }
    j << "}, \"steps\": " << c.steps << ", \"seconds\": " << Json::Number(seconds)
      << ", \"compaction_seconds\": " << Json::Number(r.seconds) << ", \"stable\": " << (c.stable ? "true" : "false")
      << ", \"time_step\": " << Json::Number(c.timeStep) << ", \"kinetic_ratio\": " << Json::Number(c.kineticRatio)
      << ", \"mean_overlap\": " << Json::Number(c.meanOverlap) << ", \"neighbour_builds\": " << c.neighbourBuilds
      << ", \"detection_seconds\": " << Json::Number(c.detectionSeconds) << ", \"force_seconds\": " << Json::Number(c.forceSeconds)
      << ", \"radius_scale\": " << Json::Number(c.radiusScale) << ", \"cut_scale\": " << Json::Number(r.cutScale)
      << ", \"compacted_elements\": " << (r.domain.ElementCount() + r.dropped) << ",\n \"phases\": [";
    for (std::size_t k = 0; k < c.phases.size(); ++k)
      j << (k ? ", " : "") << "{\"name\": \"" << c.phases[k].name << "\", \"steps\": " << c.phases[k].steps
        << ", \"time\": " << Json::Number(c.phases[k].time) << "}";
    j << "]}\n";
    std::cout << j.str();
  } else {
    std::printf("cooker: %s %s, %ld steps in %.2f s (%d thread%s)%s\n", method, shape.c_str(), c.steps,
                seconds, Threads(), Threads() > 1 ? "s" : "",
                c.stable                           ? ""
                : o.parameters.stopCoordination > 0. ? ", stopped at the target coordination (not stable)"
                                                     : ", NOT STABLE (time limit)");
    ReportMetrics(m, out);
    for (const auto& [id, set] : r.domain.ElementSets()) std::printf("  set %-8s %zu elements\n", id.c_str(), set.Size());
  }
  if (!c.stable && !(o.parameters.stopCoordination > 0.))
    std::fprintf(stderr, "cooker: warning: the compaction stopped at its time limit before the "
                         "sample was stable (kinetic/potential %.3g)\n", c.kineticRatio);
  return 0;
}

// --- chain and lattice (unchanged behaviour)

DEM::DiscreteDomain CookLattice(const std::string& command, const std::string& shape,
                                const Arguments& a) {
  const double density = a.Number("--density", 2201.);
  if (command == "chain") {
    a.Allow({"--count", "--radius", "--density", "--out", "--json"}, "cooker chain");
    return LatticeCooker::Chain(CookerCount(a), a.Number("--radius"), density);
  }
  if (shape.empty())
    throw Util::Error("lattice needs a shape: cylinder or box", {}, "run 'cooker --help'");
  if (shape == "cylinder") {
    a.Allow({"--length", "--radius", "--count", "--density", "--out", "--json"},
            "cooker lattice cylinder");
    return LatticeCooker::Cylinder(a.Number("--length"), a.Number("--radius"), CookerCount(a), density);
  }
  if (shape == "box") {
    a.Allow({"--size", "--count", "--density", "--out", "--json"}, "cooker lattice box");
    const Eigen::Vector3d size(a.Number("--size", {}, 0), a.Number("--size", {}, 1),
                               a.Number("--size", {}, 2));
    return LatticeCooker::Box(size, CookerCount(a), density);
  }
  throw Util::Error("unknown shape '" + shape + "'", {}, "shapes: cylinder, box");
}

void ReportLattice(const DEM::DiscreteDomain& d, const std::string& out, bool json) {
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

// --- bench-detection

int BenchCommand(const Arguments& a) {
  a.Allow({"--counts", "--steps", "--repeats", "--threads", "--json"}, "cooker bench-detection");
  SetThreads(a);
  std::vector<long> counts;
  std::stringstream list(a.Text("--counts", std::string("10000,30000,100000")));
  for (std::string item; std::getline(list, item, ',');) {
    const auto v = Util::StringConversion::ToDouble(item);
    if (!v || *v < 10 || *v != std::floor(*v)) throw Util::Error("--counts: bad count '" + item + "'");
    counts.push_back(static_cast<long>(*v));
  }
  const long steps = a.Integer("--steps", 200, 1, 1'000'000'000L);
  const long repeats = a.Integer("--repeats", 3, 1, 1'000'000L);
  const auto rows = DetectionBenchmark::Run(counts, static_cast<int>(steps), static_cast<int>(repeats));
  if (a.Has("--json")) {
    std::printf("[");
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto& r = rows[k];
      std::printf("%s{\"elements\": %ld, \"threads\": %d, \"build_seconds\": %s, \"step_seconds\": %s, "
                  "\"detection_per_step_seconds\": %s, \"builds\": %ld, \"steps\": %ld, \"pairs_per_element\": %s}",
                  k ? ", " : "", r.elements, Threads(), Json::Number(r.buildSeconds).c_str(),
                  Json::Number(r.stepSeconds).c_str(), Json::Number(r.detectionPerStep).c_str(), r.builds, r.steps,
                  Json::Number(r.pairs).c_str());
    }
    std::printf("]\n");
    return 0;
  }
  std::printf("contact detection, %d thread(s), best of %ld repeats of %ld steps\n", Threads(), repeats, steps);
  std::printf("%9s %12s %14s %12s %14s %16s %8s %8s\n", "elements", "build [ms]", "build/elem [ns]",
              "step [ms]", "step/elem [ns]", "detect/step [ms]", "builds", "pairs/el");
  for (const auto& r : rows)
    std::printf("%9ld %12.3f %14.1f %12.3f %14.1f %16.4f %8ld %8.2f\n", r.elements, 1e3 * r.buildSeconds,
                1e9 * r.buildSeconds / r.elements, 1e3 * r.stepSeconds, 1e9 * r.stepSeconds / r.elements,
                1e3 * r.detectionPerStep, r.builds, r.pairs);
  return 0;
}

} // namespace

int main(int argc, char* argv[]) {
  // A step takes about a millisecond and ends with OpenMP barriers. With the default (active)
  // wait policy, a thread that reaches a barrier spins; on a shared machine its partner, off
  // its core, waits for the spinner's time slice: 2 threads ran 30x slower than 1 on a loaded
  // 2-core machine, and 1.7x faster than 1 with the passive policy. libgomp reads the policy
  // when it loads, before main, so the cooker restarts itself once with it set (unless the
  // user chose one).
  if (!std::getenv("OMP_WAIT_POLICY") && setenv("OMP_WAIT_POLICY", "PASSIVE", 1) == 0)
    execv("/proc/self/exe", argv); // returns only on failure: then go on as we are
  try {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
      std::cout << Usage;
      return argc < 2 ? 1 : 0;
    }
    const std::string command = argv[1];
    // lattice SHAPE: the shape is the word after the command.
    const bool shaped = command == "lattice" && argc > 2 && argv[2][0] != '-';
    const std::string latticeShape = shaped ? argv[2] : "";
    const Arguments a("cooker", CookerFlags(), argc, argv, shaped ? 3 : 2);
    if (a.Has("--help")) {
      std::cout << Usage;
      return 0;
    }
    if (command == "cylinder" || command == "box") return CookCommand(command, a);
    if (command == "bench-detection") return BenchCommand(a);
    if (command != "chain" && command != "lattice")
      throw Util::Error("unknown shape or command '" + command + "'", {},
                        "shapes: cylinder, box; other commands: chain, lattice (run 'cooker --help')");
    const std::string out = a.Text("--out");
    const DEM::DiscreteDomain domain = CookLattice(command, latticeShape, a);
    DEM::DomainFile::Save(domain, out);
    ReportLattice(domain, out, a.Has("--json"));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "cooker: error: " << e.what() << '\n';
    return 1;
  }
}
