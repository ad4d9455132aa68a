#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace Lapping {

// The parameters of one lapping run, as a process engineer gives them (thesis §4.3.5, Tables
// 4.4-4.7), and their DEM counterparts.
struct SceneOptions {
  std::optional<double> preloadMass;  // kg (eq 4.16), default 1.6
  std::optional<double> preloadForce; // N, instead of the mass
  double sampleRadius = 0.025;        // m, R_s of eq 4.16 (Fig 4.13: 2.5 cm)
  double toolSpeed = 0.;              // m/s (eq 4.17)
  double abrasiveRadius = 10e-6;      // m
  std::optional<double> concentration; // volume fraction of the slurry (eq 4.18), default 0.06
  std::optional<long> abrasives;       // or the count itself
  std::string mode = "SemiFree";       // SemiFree, Bound or Free (thesis §4.3.4)
  bool rigidWall = true;               // the top wall one body, or each element alone
  double duration = 1e-3;              // s
  std::uint64_t seed = 1;              // places the abrasives
  // 1/k of eq 4.13 (the thesis's k = 2 pi: 0.159); 0.8 is 0.855 of the stability limit on the
  // lapping block (docs/decisions.md, "Lapping scene", time step).
  double timeStepRatio = 0.8;
  double viscosity = 1e-3;             // Pa s, water
  long frames = 0;                     // VTK frames over the run (0: the last state only)
  double sensorInterval = 0.2e-6;      // s between two rows of Sensors.txt
  double damageInterval = 5e-6;        // s between two damage measurements
};

// A scene ready to run: the block placed on its abrasives above the tool, and the parameters
// of examples/lapping/Lapping.inp.
struct LappingScene {
  static constexpr double ToolRadius = 0.15; // m, R_max of eq 4.17 (point C of Fig 4.14)
  // Abrasives (alumina) and tool (cast iron): GAP-19 names neither; docs/decisions.md.
  static constexpr double AbrasiveYoung = 375e9, AbrasivePoisson = 0.22, AbrasiveDensity = 3950.;
  static constexpr double ToolYoung = 110e9, ToolPoisson = 0.26, ToolDensity = 7150.;

  DEM::DiscreteDomain domain;
  long abrasives = 0;
  double elementRadius = 0.;  // m, the block's mean
  double timeStep = 0.;       // s: eq 4.13 per interaction (as the thesis words it), x ratio
  double stabilityLimit = 0.; // s: velocity Verlet's, 2 / omega_max of the bonded block
  long iterations = 0;
  std::map<std::string, std::string> parameters; // Lapping.inp's -D values (but sample, out)

  // Eq 4.17: v = R_max omega.
  static double ToolSpeedOfRpm(double rpm);
  // Eq 4.18: N_ab = c V_sl / V_ab, V_sl = 2 L_X L_Z R_ab (one layer), rounded.
  static long AbrasiveCount(double concentration, double radius, double lx, double lz);
  // Util::Error for non-physical options, or abrasives that do not fit one layer.
  static LappingScene Build(const DEM::DiscreteDomain& block, const SceneOptions& options);
};

} // namespace Lapping
