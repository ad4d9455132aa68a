// granoo-lapping: the lapping experiment of thesis ch.4 (docs/lapping.md).
//   granoo-lapping block ...     the double-periodic silica block
//   granoo-lapping run ...       one run: scene, simulation, post-processing
//   granoo-lapping campaign ...  the nine runs of thesis Table 4.8 over several seeds
#include "LappingAnalysis.hpp"
#include "LappingBlock.hpp"
#include "LappingCampaign.hpp"
#include "LappingReport.hpp"
#include "LappingRun.hpp"
#include "LappingScene.hpp"
#include "MicroParameters.hpp"

#include "GranOO/Cluster/Ranks.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Util/CommandLine.hpp"
#include "GranOO/Util/Error.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include <unistd.h>

namespace {

const char* Usage =
    "usage:\n"
    "  granoo-lapping block [--size L] [--width W] [--radius R] [--dispersion CHI] [--seed S]\n"
    "                       [--calibration DIR/calibration.json] [--threads T] --out block.gdd\n"
    "  granoo-lapping run --block block.gdd [--preload-kg M | --preload-force F]\n"
    "                     [--tool-rpm W | --tool-speed V] [--abrasive-radius R]\n"
    "                     [--concentration C | --abrasives N] [--abrasive-mode MODE]\n"
    "                     [--duration T] [--seed S] [--threads T] [--frames N]\n"
    "                     [--checkpoint-every N] [--restart] --out DIR\n"
    "  granoo-lapping campaign --block block.gdd [--seeds K] [--key-seeds K2]\n"
    "                          [--runs all|NAME,...] [--jobs J] [--block-seeds]\n"
    "                          [--checkpoint-every N] --out DIR\n"
    "\n"
    "The lapping of fused silica simulated as in thesis ch.4: a silica block, periodic along X\n"
    "and Z, pressed by its top wall onto one layer of abrasives that the tool, a plane at Y = 0,\n"
    "drags along X through a viscous film; broken beams are the micro-cracks whose depths\n"
    "below the abraded surface give the subsurface damage (SSD).\n"
    "\n"
    "block: cooks the block (radius growth, flat bottom and top faces) and gives every bond\n"
    "  the calibrated beam of --calibration (granoo-calibrate's calibration.json; default the\n"
    "  built-in examples/micro-parameters.json); prints its element and bond counts.\n"
    "  --size L            edge of the cubic block [m] (default 150e-6, thesis Fig 4.13)\n"
    "  --width W           or its edge along X and Z (the lapped face) when not L [m]\n"
    "  --radius R          mean element radius [m] (default 4.7e-6, thesis §4.4.5)\n"
    "  --dispersion CHI    radius dispersion (default 0.25, thesis eq 3.6)\n"
    "  --seed S            packing seed (default 1)\n"
    "  --beam-damping A    damping ratio of the beams (default 0.01, thesis Table 4.3)\n"
    "\n"
    "run: builds the scene of thesis Fig 4.5 on BLOCK, runs it and post-processes it into\n"
    "  DIR/results.json, the time series (Sensors.txt, Damage.txt) and the figures. Defaults:\n"
    "  the thesis's reference run (1.6 kg, 15 rpm, 10 um abrasives at 6 %, 1 ms).\n"
    "  --preload-kg M      preload mass [kg], eq 4.16 on a 25 mm sample (default 1.6)\n"
    "  --preload-force F   or the preload on the block [N] (thesis: 1.8e-4)\n"
    "  --tool-rpm W        tool rotation [rpm], v = 0.15 m x omega (eq 4.17; default 15)\n"
    "  --tool-speed V      or the tool speed [m/s]\n"
    "  --abrasive-radius R abrasive radius [m] (default 10e-6)\n"
    "  --concentration C   abrasive volume fraction of the slurry, one layer (eq 4.18;\n"
    "                      default 0.06)\n"
    "  --abrasives N       or the number of abrasives\n"
    "  --abrasive-mode M   semi-free (default: X with the tool, Y held, Z free), bound or free\n"
    "  --duration T        simulated time [s] (default 1e-3)\n"
    "  --seed S            places the abrasives (default 1)\n"
    "  --frames N          VTK frames (ParaView, DIR/Lapping.pvd) over the run (default 0)\n"
    "  --top-wall W        rigid (default: the top layer moves as one body) or per-element\n"
    "                      (each of its elements alone, F_pr / N each; eq 4.14)\n"
    "  --time-step-ratio Q dt = Q min sqrt(M/K) over the interactions (eq 4.13; default\n"
    "                      0.8, 0.86 of the stability limit; the thesis's k = 2 pi: 0.159)\n"
    "  --checkpoint-every N  DIR/checkpoint.gdd every N steps and on SIGINT/SIGTERM (then\n"
    "                      stops, exit status 128 + the signal; docs/checkpoint.md)\n"
    "  --restart           continues the run of DIR from DIR/checkpoint.gdd (same options)\n"
    "\n"
    "campaign: the nine runs of thesis Table 4.8 (reference, pressure-minus, pressure-plus,\n"
    "  speed-minus, speed-plus, radius-minus, radius-plus, concentration-plus,\n"
    "  concentration-plus-plus) on the same block, seeds 1..K each (K2 for the reference and the\n"
    "  abrasive-radius series), J runs at a time, in DIR/<run>/seed<S>; a finished run is not\n"
    "  redone (resumable). Then DIR/table.md (our Table 4.9 beside the thesis's), DIR/trends.md\n"
    "  (Table 4.10) and the figures.\n"
    "  --seeds K           seeds per run (default 3); --key-seeds K2 (default K)\n"
    "  --runs LIST         some runs only (default all)\n"
    "  --jobs J            runs at a time (default 1); each gets threads / J threads\n"
    "  --block-seeds       seed S also cooks its own block (--size, --radius as for block)\n"
    "  --duration-scale F  every run's duration x F (quick checks)\n"
    "  --time-step-ratio Q passed to every run\n"
    "  --checkpoint-every N  each run's DIR/checkpoint.gdd every N steps (default 200000; 0:\n"
    "                      none). SIGINT/SIGTERM stops the campaign and its runs (exit status\n"
    "                      128 + the signal); run the same command again to go on: a stopped\n"
    "                      or killed run continues from its checkpoint\n"
    "  Under 'mpirun -np N granoo-lapping campaign ...' the N ranks share the runs (run k on\n"
    "  rank k mod N, J at a time on each, the machine's cores shared among its ranks), with\n"
    "  the results of a local campaign; DIR must be on a file system every rank sees, and\n"
    "  rank 0 writes the tables (docs/scaling.md).\n"
    "\n"
    "Common: --threads T (default: all cores), --quiet (no progress line), --help.\n";

int Cores() {
  const unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

Lapping::MicroParameters Micro(const Util::CommandLine& a) {
  return a.Has("--calibration") ? Lapping::MicroParameters::Read(a.Text("--calibration"))
                                : Lapping::MicroParameters::BuiltIn();
}

int BlockCommand(int argc, char* argv[]) {
  const Util::CommandLine a("granoo-lapping", {{"--size", 1}, {"--width", 1}, {"--radius", 1},
                                               {"--dispersion", 1}, {"--seed", 1},
                                               {"--calibration", 1},
                                               {"--beam-damping", 1}, {"--threads", 1},
                                               {"--out", 1}, {"--quiet", 0}},
                            argc, argv, 2);
  Lapping::BlockOptions o;
  o.size = a.Number("--size", o.size);
  o.width = a.Number("--width", o.width);
  o.radius = a.Number("--radius", o.radius);
  o.dispersion = a.Number("--dispersion", o.dispersion);
  o.seed = static_cast<std::uint64_t>(a.Count("--seed", 1));
  o.beamDamping = a.Number("--beam-damping", o.beamDamping);
  const std::string out = a.Text("--out");
  const Lapping::MicroParameters micro = Micro(a);
  const long count = Lapping::LappingBlock::ElementCount(o);
#ifdef _OPENMP
  omp_set_num_threads(a.Threads(Cores()));
#endif
  if (!a.Has("--quiet"))
    std::cerr << "granoo-lapping block: cooking " << count << " elements (" << micro.source << ")\n";
  const DEM::DiscreteDomain block = Lapping::LappingBlock::Cook(o, micro);
  DEM::DomainFile::Save(block, out);
  const Eigen::Vector3d extent = Lapping::LappingBlock::Extent(o);
  std::cout << "block " << extent.x() << " x " << extent.y() << " x " << extent.z()
            << " m, mean radius " << o.radius << " m: "
            << block.ElementCount() << " elements, " << block.BondCount() << " bonds, top wall "
            << block.GetElementSet("TopWall").Size() << " elements\n-> " << out << '\n';
  return 0;
}

void PrintSummary(const Lapping::LappingAnalysis& a, const Lapping::LappingRun& run,
                  const std::string& out, bool plotted) {
  constexpr double um = 1e6;
  const auto cost = run.results.find("ns_per_element_step");
  std::printf("run: %.0f s of computation (%s ns per element-step)\n", run.seconds,
              cost == run.results.end() ? "?" : cost->second.substr(0, 6).c_str());
  std::printf("  micro-cracks (broken beams) left in the block: %.0f\n", a.cracks);
  std::printf("  c90, the depth that 9 cracks in 10 do not exceed, stabilised over the last 30 %%: "
              "%.1f um (final %.1f um; exponential decay b = %.3f /um, R^2 = %.2f)\n",
              a.c90 * um, a.c90Final * um, a.decay / um, a.rSquared);
  std::printf("  roughness of the abraded surface: rms %.2f um, pv %.1f um (initially %.2f, "
              "%.1f); read by the thesis's bare lines: rms %.2f um, pv %.1f um\n", a.rms * um,
              a.pv * um, a.rmsInitial * um, a.pvInitial * um, a.rmsLines * um, a.pvLines * um);
  std::printf("  top wall: fell %.2f um; force peaks up to %.3g N in %zu peaks (%ld broke "
              "nothing)\n", a.topWallDrop * um, a.peakForce, a.peaks.size(), a.QuietPeaks());
  std::printf("-> %s/results.json and Sensors.txt, Damage.txt, %s\n", out.c_str(),
              plotted ? "the figures histogram.png, c90.png, wall_force.png, ..."
                      : "no figures (/usr/bin/python3 with matplotlib is missing)");
}

int RunCommand(int argc, char* argv[]) {
  const Util::CommandLine a(
      "granoo-lapping",
      {{"--block", 1}, {"--preload-kg", 1}, {"--preload-force", 1}, {"--tool-rpm", 1},
       {"--tool-speed", 1}, {"--abrasive-radius", 1}, {"--concentration", 1}, {"--abrasives", 1},
       {"--abrasive-mode", 1}, {"--duration", 1}, {"--seed", 1}, {"--threads", 1},
       {"--frames", 1}, {"--time-step-ratio", 1}, {"--top-wall", 1}, {"--out", 1},
       {"--quiet", 0}, {"--checkpoint-every", 1}, {"--restart", 0}},
      argc, argv, 2);
  const auto exclusive = [&](const char* x, const char* y) {
    if (a.Has(x) && a.Has(y))
      throw Util::Error(std::string("give ") + x + " or " + y + ", not both", {}, a.HelpHint());
  };
  exclusive("--preload-kg", "--preload-force");
  exclusive("--tool-rpm", "--tool-speed");
  exclusive("--concentration", "--abrasives");
  Lapping::SceneOptions o;
  if (a.Has("--preload-kg")) o.preloadMass = a.Number("--preload-kg");
  if (a.Has("--preload-force")) o.preloadForce = a.Number("--preload-force");
  o.toolSpeed = a.Has("--tool-speed") ? a.Number("--tool-speed")
                                      : Lapping::LappingScene::ToolSpeedOfRpm(a.Number("--tool-rpm", 15.));
  o.abrasiveRadius = a.Number("--abrasive-radius", o.abrasiveRadius);
  if (a.Has("--concentration")) o.concentration = a.Number("--concentration");
  if (a.Has("--abrasives")) o.abrasives = a.Count("--abrasives");
  const std::string mode = a.Text("--abrasive-mode", std::string("semi-free"));
  o.mode = mode == "semi-free" ? "SemiFree" : mode == "bound" ? "Bound" : mode == "free" ? "Free" : mode;
  o.duration = a.Number("--duration", o.duration);
  o.seed = static_cast<std::uint64_t>(a.Count("--seed", 1));
  o.frames = a.Has("--frames") ? static_cast<long>(a.Number("--frames")) : 0;
  o.timeStepRatio = a.Number("--time-step-ratio", o.timeStepRatio);
  const std::string wall = a.Text("--top-wall", std::string("rigid"));
  if (wall != "rigid" && wall != "per-element")
    throw Util::Error("--top-wall is rigid or per-element, not '" + wall + "'", {}, a.HelpHint());
  o.rigidWall = wall == "rigid";
  const std::string blockPath = a.Text("--block"), out = a.Text("--out");
  const DEM::DiscreteDomain block = DEM::DomainFile::Load(blockPath);
  Lapping::LappingBlock::CheckBlock(block, blockPath);
  const Lapping::LappingScene scene = Lapping::LappingScene::Build(block, o);
  const bool quiet = a.Has("--quiet");
  if (!quiet)
    std::cerr << "granoo-lapping run: " << scene.domain.ElementCount() << " elements ("
              << scene.abrasives << " abrasives), dt = " << scene.timeStep << " s ("
              << scene.timeStep / scene.stabilityLimit << " of the stability limit), "
              << scene.iterations << " steps\n";
  const int threads = a.Threads(Cores());
  Lapping::RunCheckpoints checkpoints;
  checkpoints.every = a.Integer("--checkpoint-every", 0, 1, 1'000'000'000'000L);
  checkpoints.restart = a.Has("--restart");
  const Lapping::LappingRun run =
      Lapping::LappingRun::Execute(scene, out, threads, quiet, checkpoints);
  if (run.interruptedBy != 0) {
    std::cerr << "granoo-lapping run: stopped by signal " << run.interruptedBy
              << "; continue with the same options and --restart\n";
    return 128 + run.interruptedBy;
  }
  Lapping::LappingAnalysis::Context context;
  context.toolSpeed = o.toolSpeed;
  context.elementRadius = scene.elementRadius;
  context.preloadForce = std::stod(run.results.at("top_wall_preload"));
  const Lapping::LappingAnalysis analysis = Lapping::LappingAnalysis::Of(out, context);
  const bool plotted = Lapping::LappingReport::Write(
      out, {&o, &scene, &analysis, &run.results, run.seconds, scene.elementRadius});
  PrintSummary(analysis, run, out, plotted);
  return 0;
}

int Campaign(int argc, char* argv[], const Cluster::Ranks& ranks) {
  const Util::CommandLine a(
      "granoo-lapping",
      {{"--block", 1}, {"--seeds", 1}, {"--key-seeds", 1}, {"--runs", 1}, {"--jobs", 1},
       {"--block-seeds", 0}, {"--size", 1}, {"--radius", 1}, {"--duration-scale", 1},
       {"--time-step-ratio", 1}, {"--threads", 1}, {"--out", 1}, {"--quiet", 0},
       {"--checkpoint-every", 1}},
      argc, argv, 2);
  Lapping::CampaignOptions o;
  o.blockSeeds = a.Has("--block-seeds");
  o.block = o.blockSeeds ? a.Text("--block", std::string()) : a.Text("--block");
  o.out = a.Text("--out");
  o.program = std::filesystem::read_symlink("/proc/self/exe").string();
  o.seeds = a.Count("--seeds", 3);
  o.keySeeds = a.Count("--key-seeds", o.seeds);
  const std::string runs = a.Text("--runs", std::string("all"));
  if (runs != "all") {
    std::stringstream list(runs);
    for (std::string name; std::getline(list, name, ',');) o.runs.push_back(name);
  }
  o.jobs = a.Count("--jobs", 1);
  // Under mpirun the ranks of a machine share its cores.
  o.threads = std::max(
      1, static_cast<int>(a.Threads(std::max(1, Cores() / ranks.LocalSize())) / o.jobs));
  o.blockSize = a.Number("--size", o.blockSize);
  o.blockRadius = a.Number("--radius", o.blockRadius);
  o.durationScale = a.Number("--duration-scale", 1.);
  if (!(o.durationScale > 0.))
    throw Util::Error("--duration-scale must be positive", {}, a.HelpHint());
  if (a.Has("--time-step-ratio"))
    o.extra = "--time-step-ratio " + std::to_string(a.Number("--time-step-ratio"));
  o.checkpointEvery = a.Integer("--checkpoint-every", 200'000, 0, 1'000'000'000'000L);
  if (!o.blockSeeds) {
    Lapping::LappingBlock::CheckBlock(DEM::DomainFile::Load(o.block), o.block);
  }
  if (const int signal = Lapping::LappingCampaign::Execute(o, ranks)) {
    if (ranks.Root())
      std::cerr << "granoo-lapping campaign: stopped by signal " << signal
                << "; the same command continues (stopped runs from their checkpoints)\n";
    return 128 + signal;
  }
  if (ranks.Root())
    std::cout << "campaign -> " << o.out << "/table.md, trends.md, campaign.json\n";
  return 0;
}

// Only the campaign joins an mpirun launch: its runs are separate processes, which must not.
int CampaignCommand(int argc, char* argv[]) {
  Cluster::Ranks ranks(argc, argv);
  try {
    return Campaign(argc, argv, ranks);
  } catch (const std::exception& e) {
    std::cerr << "granoo-lapping: error: " << e.what() << '\n';
    ranks.Abort(1);
    return 1;
  }
}

} // namespace

int main(int argc, char* argv[]) {
  // An idle OpenMP thread spins with the active wait policy (apps/cooker/main.cpp): restart
  // once with the passive policy.
  if (!std::getenv("OMP_WAIT_POLICY") && setenv("OMP_WAIT_POLICY", "PASSIVE", 1) == 0)
    execv("/proc/self/exe", argv);
  const std::string command = argc > 1 ? argv[1] : "";
  if (command.empty() || command == "--help" || command == "-h") {
    std::cout << Usage;
    return command.empty() ? 1 : 0;
  }
  try {
    for (int i = 2; i < argc; ++i)
      if (std::string(argv[i]) == "--help") {
        std::cout << Usage;
        return 0;
      }
    if (command == "block") return BlockCommand(argc, argv);
    if (command == "run") return RunCommand(argc, argv);
    if (command == "campaign") return CampaignCommand(argc, argv);
    throw Util::Error("unknown command '" + command + "'", {}, "run 'granoo-lapping --help'");
  } catch (const std::exception& e) {
    std::cerr << "granoo-lapping: error: " << e.what() << '\n';
    return 1;
  }
}
