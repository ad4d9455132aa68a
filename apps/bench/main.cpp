// granoo-bench: cost of a processing sequence, in ns per element-step, for 1 and 2 threads;
// the run goes through ComputeProblem and the standard plugins exactly as `granoo run` does.
//  * --scene bonded (default): the Tension.inp sequence on a ~10,000-element bonded cylinder
//    (~30,000 beams; ns per bond-step too), a slightly disordered simple-cubic packing cut to
//    a cylinder (coordination ~6, like a compacted sample);
//  * --scene granular: a dense box of ~10,000 unbonded spheres in Hertz contact (coordination
//    about 5.2) between six plane walls, agitated, with ResetLoad, ApplyContactLoad and the two
//    integrators; then the same box with 5 % of its spheres three times larger.
//  * --scene file: .gdd save and load times and sizes, binary and text, of the lattice
//    cylinder or of --sample.
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/StorageBytes.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"
#include "GranOO/Util/CommandLine.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace {

const char* Usage =
    "usage: granoo-bench [--scene bonded|granular|file] [--elements N | --sample FILE.gdd]\n"
    "                    [--steps S] [--threads T1,T2,...] [--repeat R]\n"
    "bonded (default): runs the quasi-static tension processing sequence (Check, ResetLoad,\n"
    "ApplyLoad, ApplyBondLoad, IntegrateAccelerationLinear/Angular, ApplyBoundaryCondition) on\n"
    "a bonded cylinder of about N elements (default 10000), or on --sample FILE.gdd (a cooked\n"
    "sample with the element sets xMin and xMax), for S steps (default 2000) and prints ns per\n"
    "element-step and per bond-step for each thread count (default 1,2).\n"
    "granular: ResetLoad, ApplyContactLoad (Hertz, damped), IntegrateAccelerationLinear/Angular\n"
    "on a dense box of about N spheres in contact (coordination about 5.2) between six plane\n"
    "walls, then on the same box with 5 % of the spheres three times larger; prints ns per\n"
    "particle-step and the coordination.\n"
    "file: saves and loads the lattice cylinder, or --sample, as a .gdd file in the binary and\n"
    "the text encodings (best of --repeat R, default 3, in the system's temporary folder) and\n"
    "prints the times, the file sizes and the bytes per bond.\n";

DEM::DiscreteDomain Cylinder(int target) {
  // Cylinder of length 4 diameters: N = (pi/4) (D/a)^2 (4 D/a) lattice points of spacing a.
  const double r = 1e-4, a = 2. * r;
  const int across = static_cast<int>(std::lround(std::cbrt(target / M_PI)));
  const int along = 4 * across;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.01 * r, 0.01 * r);
  DEM::DiscreteDomain d;
  std::vector<long> index(static_cast<std::size_t>(along) * across * across, -1);
  auto at = [&](int i, int j, int k) -> long& { return index[(static_cast<std::size_t>(i) * across + j) * across + k]; };
  const double centre = 0.5 * (across - 1);
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < across; ++j)
      for (int k = 0; k < across; ++k)
        if (std::hypot(j - centre, k - centre) <= 0.5 * across)
          at(i, j, k) = d.AddSphere(Eigen::Vector3d(a * i + jitter(rng), a * (j - centre) + jitter(rng),
                                                    a * (k - centre) + jitter(rng)),
                                    r, 2500.);
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < across; ++j)
      for (int k = 0; k < across; ++k) {
        if (at(i, j, k) < 0) continue;
        const auto self = static_cast<std::uint32_t>(at(i, j, k));
        if (i + 1 < along && at(i + 1, j, k) >= 0) d.AddBond(self, at(i + 1, j, k));
        if (j + 1 < across && at(i, j + 1, k) >= 0) d.AddBond(self, at(i, j + 1, k));
        if (k + 1 < across && at(i, j, k + 1) >= 0) d.AddBond(self, at(i, j, k + 1));
      }
  auto& xMin = d.CreateElementSet("xMin");
  auto& xMax = d.CreateElementSet("xMax");
  for (int j = 0; j < across; ++j)
    for (int k = 0; k < across; ++k) {
      if (at(0, j, k) >= 0) xMin.Add(at(0, j, k));
      if (at(along - 1, j, k) >= 0) xMax.Add(at(along - 1, j, k));
    }
  return d;
}

// The granular box, packed here: N spheres (5 % of them three times larger with someLarge)
// placed at random without overlap in a cube at a packing fraction of 0.25 between six plane
// walls, then grown
// together (radius x 1.002 every 20 steps) under Hertz contact and a strong viscous damping,
// each growth after the forces have relaxed, until the spheres touch 5.2 others on average
// (a just-jammed frictionless packing); the packing is then scaled so that the small spheres
// are glass beads of 1 mm radius, and the spheres get a small agitation.
constexpr double GrainRadius = 1e-3, GrainModulus = 70e9, GrainPoisson = 0.22;
constexpr double GrainDensity = 2500., TargetCoordination = 5.2;

// A stable step for the Hertz contact of two small grains at an overlap of 1e-3 of their
// radius: a fifth of sqrt(m / k), k = dF/d(delta) = 2 E* sqrt(R* delta).
double GranularTimeStep() {
  const double r = GrainRadius, delta = 1e-3 * r;
  const double eStar = GrainModulus / (2. * (1. - GrainPoisson * GrainPoisson));
  const double k = 2. * eStar * std::sqrt(0.5 * r * delta);
  return 0.2 * std::sqrt(GrainDensity * 4. / 3. * M_PI * r * r * r / k);
}

// Sphere/sphere contacts per sphere, twice (each contact has two ends).
double Coordination(const DEM::DiscreteDomain& d, std::size_t spheres) {
  std::size_t pairs = 0;
  for (std::size_t k = 0; k < d.ContactCount(); ++k)
    if (!d.Elements().IsPlane(d.Contacts().first[k])) ++pairs;
  return 2. * static_cast<double>(pairs) / static_cast<double>(spheres);
}

DEM::DiscreteDomain GranularBox(int count, bool someLarge) {
  const int large = someLarge ? count / 20 : 0; // placed first: the small ones fill around them
  const auto sizeOf = [&](int i) { return i < large ? 3. : 1.; };
  double volume = 0.; // of the spheres at the final small radius
  for (int i = 0; i < count; ++i) volume += std::pow(sizeOf(i) * GrainRadius, 3) * 4. / 3. * M_PI;
  const double side = std::cbrt(volume / 0.62); // about the jammed fraction
  const double shrink = std::cbrt(0.25 / 0.62); // start at a packing fraction of 0.25
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0., 1.);
  DEM::DiscreteDomain d;
  for (int i = 0; i < count; ++i) { // random sequential addition: no overlap to start with
    const double r = shrink * sizeOf(i) * GrainRadius;
    for (bool placed = false; !placed;) {
      const Eigen::Vector3d p(r + (side - 2. * r) * u(rng), r + (side - 2. * r) * u(rng),
                              r + (side - 2. * r) * u(rng));
      placed = true;
      for (std::uint32_t j = 0; j < d.ElementCount() && placed; ++j)
        placed = (d.Elements().position.Get(j) - p).norm() >= r + d.Elements().radius[j];
      if (placed) d.AddSphere(p, r, GrainDensity);
    }
  }
  for (int axis = 0; axis < 3; ++axis) { // the solid lies behind each wall's normal
    d.AddPlane(Eigen::Vector3d::Zero(), Eigen::Vector3d::Unit(axis));
    d.AddPlane(side * Eigen::Vector3d::Unit(axis), -Eigen::Vector3d::Unit(axis));
  }
  d.timeStep = GranularTimeStep();
  DEM::ContactUpdate contacts("Hertz", {GrainModulus, GrainPoisson}, {0.3}); // frictionless
  DEM::ElementArrays& e = d.Elements();
  for (int step = 0; step < 100000; ++step) {
    e.force.Fill(0.);
    e.torque.Fill(0.);
    contacts.Apply(d);
    DEM::VelocityVerlet::IntegrateLinear(d);
    DEM::VelocityVerlet::IntegrateAngular(d);
    for (DEM::Vec3Array* v : {&e.velocity, &e.angularVelocity}) // relaxation, not dynamics
      for (double* x : {v->x.data(), v->y.data(), v->z.data()})
        for (int i = 0; i < count; ++i) x[i] *= 0.9;
    if (step % 20 != 19) continue;
    if (Coordination(d, count) >= TargetCoordination) break;
    for (int i = 0; i < count; ++i) {
      e.radius[i] *= 1.002;
      d.SetDensity(i, GrainDensity);
    }
  }
  if (Coordination(d, count) < TargetCoordination)
    throw std::runtime_error("the granular box did not pack to coordination 5.2");
  // Scale the packing (a Hertz packing in equilibrium stays so: every force scales alike) so
  // that the small spheres have the radius of the beads.
  const double scale = GrainRadius / e.radius[count - 1];
  for (std::uint32_t i = 0; i < e.Size(); ++i) {
    e.position.Set(i, scale * e.position.Get(i));
    if (e.IsPlane(i)) continue;
    e.radius[i] *= scale;
    d.SetDensity(i, GrainDensity);
  }
  std::normal_distribution<double> agitation(0., 1e-3); // m/s
  e.acceleration.Fill(0.);
  e.angularAcceleration.Fill(0.);
  e.angularVelocity.Fill(0.);
  d.linearAccelerationKnown = d.angularAccelerationKnown = false;
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(count); ++i)
    e.velocity.Set(i, Eigen::Vector3d(agitation(rng), agitation(rng), agitation(rng)));
  d.ResetReferenceState();
  return d;
}

const char* GranularInput = R"(<GranOO>
  <ComputeProblem TotIteration="${steps}" OutDir="${out}" TimeStep="${dt}"/>
  <SampleFile File="${sample}"/>
  <Processing>
    <PlugIn Id="ResetLoad"/>
    <PlugIn Id="ApplyContactLoad" Law="Hertz" YoungModulus="${E}" PoissonRatio="${nu}"
            DampingRatio="0.1" Friction="0.5"/>
    <PlugIn Id="IntegrateAccelerationLinear"/>
    <PlugIn Id="IntegrateAccelerationAngular"/>
  </Processing>
</GranOO>
)";

const char* Input = R"(<GranOO>
  <ComputeProblem TotIteration="${steps}" OutDir="${out}"/>
  <SampleFile File="${sample}"/>
  <PreProcessing>
    <PlugIn Id="ConvertBondToBeam" YoungModulus="269.5e9" RadiusRatio="0.68" PoissonRatio="0.3"/>
    <PlugIn Id="ComputeOptimalTimeStep" Ratio="0.14"/>
  </PreProcessing>
  <Processing>
    <PlugIn Id="Check"/>
    <PlugIn Id="ResetLoad"/>
    <PlugIn Id="ApplyLoad"/>
    <PlugIn Id="ApplyBondLoad"/>
    <PlugIn Id="IntegrateAccelerationLinear"/>
    <PlugIn Id="IntegrateAccelerationAngular"/>
    <PlugIn Id="ApplyBoundaryCondition"/>
  </Processing>
  <MathFunction Id="Ramp"><RampAndConstant Limit="1000" Constant="1e-2"/></MathFunction>
  <Load Id="Pull" DiscreteElement3DSetId="xMax">
    <TotalForce><Vector3D X="Ramp" Y="0" Z="0"/></TotalForce>
  </Load>
  <BoundaryCondition Id="Clamp" DiscreteElement3DSetId="xMin">
    <Displacement><Vector3D X="0" Y="0" Z="0"/><Quaternion3D Qx="0" Qy="0" Qz="0" Qreal="1"/></Displacement>
  </BoundaryCondition>
</GranOO>
)";

namespace fs = std::filesystem;

// Wall time of Execute() for `iterations` steps of `input` on `sample`; `end`, when given,
// receives the final domain.
double Timed(const fs::path& dir, const std::string& input, const std::string& sample,
             std::map<std::string, std::string> parameters, int threads, int iterations,
             DEM::DiscreteDomain* end = nullptr) {
  DEM::ComputeProblem::Options options;
  options.threads = threads;
  options.quiet = true;
  parameters["steps"] = std::to_string(iterations);
  parameters["out"] = (dir / "out").string();
  parameters["sample"] = (dir / sample).string();
  options.parameters = parameters;
  DEM::ComputeProblem problem((dir / input).string(), options);
  const auto start = std::chrono::steady_clock::now();
  problem.Execute();
  const auto stop = std::chrono::steady_clock::now();
  if (end) *end = problem.Domain();
  return std::chrono::duration<double, std::nano>(stop - start).count();
}

// The processing loop alone: `steps` iterations minus a run with none (reading the sample,
// pre- and post-processing).
double LoopTime(const fs::path& dir, const std::string& input, const std::string& sample,
                const std::map<std::string, std::string>& parameters, int threads, int steps,
                DEM::DiscreteDomain* end = nullptr) {
  return Timed(dir, input, sample, parameters, threads, steps, end) -
         Timed(dir, input, sample, parameters, threads, 0);
}

// On `samplePath` when given (its element sets xMin and xMax are the ends), else on the lattice
// cylinder of about `elements` elements.
void BenchBonded(const fs::path& dir, int elements, const std::string& samplePath, int steps,
                 const std::vector<int>& threads) {
  const DEM::DiscreteDomain sample =
      samplePath.empty() ? Cylinder(elements) : DEM::DomainFile::Load(samplePath);
  for (const char* face : {"xMin", "xMax"})
    if (!sample.HasElementSet(face))
      throw Util::Error("the sample has no element set '" + std::string(face) + "'",
                        Util::SourceLocation{samplePath, 0, {}, {}},
                        "cook it with `cooker cylinder` or `cooker box`");
  DEM::DomainFile::Save(sample, (dir / "cylinder.gdd").string());
  std::ofstream(dir / "bench.inp") << Input;
  std::printf("sample: %zu elements, %zu beams, %d steps\n", sample.ElementCount(),
              sample.BondCount(), steps);
  double single = 0.;
  DEM::DiscreteDomain end; // as the run left it: its bonds are beams
  for (int t : threads) {
    const double ns = LoopTime(dir, "bench.inp", "cylinder.gdd", {}, t, steps,
                               t == threads.front() ? &end : nullptr);
    if (t == threads.front()) single = ns;
    std::printf("threads %d: %7.1f ns per element-step, %6.1f ns per bond-step, speed-up %.2f\n",
                t, ns / (static_cast<double>(steps) * sample.ElementCount()),
                ns / (static_cast<double>(steps) * sample.BondCount()), single / ns);
  }
  const DEM::StorageBytes bytes = DEM::StorageBytes::Of(end);
  std::printf("storage: %zu bytes per element, %zu per bond (the step's arrays, StorageBytes; "
              "%.1f MB held)\n",
              bytes.perElement, bytes.perBond, static_cast<double>(bytes.held) / 1e6);
}

void BenchGranular(const fs::path& dir, int elements, int steps, const std::vector<int>& threads) {
  std::ofstream(dir / "granular.inp") << GranularInput;
  char dt[32];
  std::snprintf(dt, sizeof dt, "%.17g", GranularTimeStep());
  const std::map<std::string, std::string> parameters{
      {"dt", dt}, {"E", std::to_string(GrainModulus)}, {"nu", std::to_string(GrainPoisson)}};
  for (const bool someLarge : {false, true}) {
    const DEM::DiscreteDomain sample = GranularBox(elements, someLarge);
    const std::size_t spheres = sample.ElementCount() - 6;
    DEM::DomainFile::Save(sample, (dir / "box.gdd").string());
    std::printf("%s: %zu spheres, 6 walls, packed to coordination %.2f, %d steps of %s s\n",
                someLarge ? "box with 5 % of the spheres 3x larger" : "box of equal spheres",
                spheres, Coordination(sample, spheres), steps, dt);
    double single = 0.;
    for (int t : threads) {
      DEM::DiscreteDomain end;
      const double ns = LoopTime(dir, "granular.inp", "box.gdd", parameters, t, steps, &end);
      if (t == threads.front()) single = ns;
      std::printf("threads %d: %7.1f ns per particle-step, speed-up %.2f, coordination %.2f, "
                  "%zu contacts\n",
                  t, ns / (static_cast<double>(steps) * spheres), single / ns,
                  Coordination(end, spheres), end.ContactCount());
    }
  }
}

template <class F>
double Seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The best of `repeat` saves and loads in each encoding; the bytes per bond are the file's
// less that of the elements alone, per bond.
void BenchFile(const fs::path& dir, const DEM::DiscreteDomain& sample, int repeat) {
  using DEM::DomainFile;
  DEM::DiscreteDomain elements;
  elements.Elements() = sample.Elements();
  std::printf("sample: %zu elements, %zu bonds\n", sample.ElementCount(), sample.BondCount());
  const std::string path = (dir / "io.gdd").string(), alone = (dir / "elements.gdd").string();
  for (const auto encoding : {DomainFile::Encoding::Binary, DomainFile::Encoding::Text}) {
    double save = HUGE_VAL, load = HUGE_VAL;
    for (int k = 0; k < repeat; ++k) {
      save = std::min(save, Seconds([&] {
                        DomainFile::Save(sample, path, DomainFile::Compression::None, nullptr,
                                         encoding);
                      }));
      load = std::min(load, Seconds([&] { (void)DomainFile::Load(path); }));
    }
    DomainFile::Save(elements, alone, DomainFile::Compression::None, nullptr, encoding);
    const double bytes = static_cast<double>(fs::file_size(path));
    const double perBond = (bytes - static_cast<double>(fs::file_size(alone))) /
                           static_cast<double>(std::max<std::size_t>(sample.BondCount(), 1));
    std::printf("%-6s: %9.1f MB, %6.1f bytes per bond; save %7.3f s, load %7.3f s\n",
                encoding == DomainFile::Encoding::Binary ? "binary" : "text", bytes / 1e6,
                perBond, save, load);
  }
}

// --threads T1,T2,...: each a thread count in [1, Util::CommandLine::MaxThreads].
std::vector<int> ThreadCounts(const std::string& list) {
  std::vector<int> counts;
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    const std::optional<int> t = Util::StringConversion::ToInt(item);
    if (!t || *t < 1 || *t > Util::CommandLine::MaxThreads)
      throw Util::Error("--threads: '" + item + "' is not a thread count in [1, " +
                            std::to_string(Util::CommandLine::MaxThreads) + "]",
                        {}, "e.g. --threads 1,2");
    counts.push_back(*t);
  }
  if (counts.empty()) throw Util::Error("--threads lists no thread count", {}, "e.g. --threads 1,2");
  return counts;
}

} // namespace

int main(int argc, char* argv[]) {
  int elements = 10000, steps = 2000, repeat = 3;
  std::vector<int> threads{1, 2};
  std::string scene = "bonded", samplePath;
  try {
    const Util::CommandLine a("granoo-bench",
                              {{"--scene", 1}, {"--elements", 1}, {"--sample", 1},
                               {"--steps", 1}, {"--threads", 1}, {"--repeat", 1},
                               {"--help", 0}, {"-h", 0}},
                              argc, argv);
    if (a.Has("--help") || a.Has("-h")) {
      std::cout << Usage;
      return 0;
    }
    scene = a.Text("--scene", scene);
    if (scene != "bonded" && scene != "granular" && scene != "file")
      throw Util::Error("--scene takes bonded, granular or file, not '" + scene + "'");
    elements = static_cast<int>(a.Integer("--elements", elements, 1, 100'000'000L));
    steps = static_cast<int>(a.Integer("--steps", steps, 1, 1'000'000'000L));
    repeat = static_cast<int>(a.Integer("--repeat", repeat, 1, 100L));
    if (a.Has("--threads")) threads = ThreadCounts(a.Text("--threads"));
    samplePath = a.Text("--sample", std::string());
    if (!samplePath.empty() && scene == "granular")
      throw Util::Error("--sample is for the bonded and file scenes");
  } catch (const std::exception& e) {
    std::cerr << "granoo-bench: error: " << e.what() << '\n';
    return 1;
  }
  try {
    const fs::path dir = fs::temp_directory_path() / ("granoo-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    if (scene == "granular") BenchGranular(dir, elements, steps, threads);
    else if (scene == "file")
      BenchFile(dir, samplePath.empty() ? Cylinder(elements) : DEM::DomainFile::Load(samplePath),
                repeat);
    else BenchBonded(dir, elements, samplePath, steps, threads);
    fs::remove_all(dir);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "granoo-bench: error: " << e.what() << '\n';
    return 1;
  }
}
