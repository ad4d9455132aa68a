// granoo-bench: cost of the Tension.inp processing sequence on a ~10,000-element bonded
// cylinder (~30,000 beams), in ns per element-step and per bond-step, for 1 and 2 threads.
// The sample is a slightly disordered simple-cubic packing cut to a cylinder (coordination ~6,
// like a compacted sample), written to a temporary .gdd; the run goes through ComputeProblem
// and the standard plugins exactly as `granoo run` does.
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DomainFile.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include <unistd.h>

namespace {

const char* Usage =
    "usage: granoo-bench [--elements N] [--steps S] [--threads T1,T2,...]\n"
    "Runs the quasi-static tension processing sequence (Check, ResetLoad, ApplyLoad,\n"
    "ApplyBondLoad, IntegrateAccelerationLinear/Angular, ApplyBoundaryCondition) on a bonded\n"
    "cylinder of about N elements (default 10000) for S steps (default 2000) and prints ns per\n"
    "element-step and per bond-step for each thread count (default 1,2).\n";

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

} // namespace

int main(int argc, char* argv[]) {
  int elements = 10000, steps = 2000;
  std::vector<int> threads{1, 2};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << Usage;
      return 0;
    } else if (a == "--elements" && i + 1 < argc) {
      elements = std::atoi(argv[++i]);
    } else if (a == "--steps" && i + 1 < argc) {
      steps = std::atoi(argv[++i]);
    } else if (a == "--threads" && i + 1 < argc) {
      threads.clear();
      for (std::string list = argv[++i]; !list.empty();) {
        const auto comma = list.find(',');
        threads.push_back(std::atoi(list.substr(0, comma).c_str()));
        list = comma == std::string::npos ? "" : list.substr(comma + 1);
      }
    } else {
      std::cerr << "granoo-bench: unknown argument '" << a << "'\n" << Usage;
      return 1;
    }
  }
  try {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("granoo-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const DEM::DiscreteDomain sample = Cylinder(elements);
    DEM::DomainFile::Save(sample, (dir / "cylinder.gdd").string());
    std::ofstream(dir / "bench.inp") << Input;
    std::printf("sample: %zu elements, %zu beams, %d steps\n", sample.ElementCount(),
                sample.BondCount(), steps);
    // Time of Execute() for `steps` iterations minus that of a run with none (reading the
    // sample, pre- and post-processing): what remains is the processing loop alone.
    auto run = [&](int threadCount, int iterations) {
      DEM::ComputeProblem::Options options;
      options.threads = threadCount;
      options.quiet = true;
      options.parameters = {{"steps", std::to_string(iterations)},
                            {"out", (dir / "out").string()},
                            {"sample", (dir / "cylinder.gdd").string()}};
      DEM::ComputeProblem problem((dir / "bench.inp").string(), options);
      const auto start = std::chrono::steady_clock::now();
      problem.Execute();
      return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    };
    double single = 0.;
    for (int t : threads) {
      const double ns = run(t, steps) - run(t, 0);
      const double perElement = ns / (static_cast<double>(steps) * sample.ElementCount());
      const double perBond = ns / (static_cast<double>(steps) * sample.BondCount());
      if (t == threads.front()) single = ns;
      std::printf("threads %d: %7.1f ns per element-step, %6.1f ns per bond-step, speed-up %.2f\n", t,
                  perElement, perBond, single / ns);
    }
    fs::remove_all(dir);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "granoo-bench: error: " << e.what() << '\n';
    return 1;
  }
}
