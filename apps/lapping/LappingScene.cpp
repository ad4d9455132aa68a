#include "LappingScene.hpp"

#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/ExternalSurface.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/Json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace Lapping {

namespace {

constexpr int X = 0, Y = 1, Z = 2;
// Random sequential addition jams near a coverage of 0.547 of the plane: beyond it a single
// layer of equal discs cannot be placed at random.
constexpr double JammingCoverage = 0.547;

void CheckOptions(const SceneOptions& o) {
  const auto positive = [](double v) { return v > 0. && std::isfinite(v); };
  if (o.preloadMass && !positive(*o.preloadMass))
    throw Util::Error("--preload-kg must be a positive mass", {}, "the thesis's: 0.8, 1.6, 2.4");
  if (o.preloadForce && !positive(*o.preloadForce))
    throw Util::Error("--preload-force must be a positive force in N", {}, "the thesis's 1.8e-4");
  if (!positive(o.toolSpeed))
    throw Util::Error("the tool speed must be positive", {}, "--tool-rpm 15 or --tool-speed 0.24");
  if (!positive(o.abrasiveRadius))
    throw Util::Error("--abrasive-radius must be a positive length in m", {}, "e.g. 10e-6");
  if (o.concentration && !(positive(*o.concentration) && *o.concentration < 1.))
    throw Util::Error("--concentration is a volume fraction in (0, 1)", {}, "the thesis's: 0.06");
  if (o.abrasives && *o.abrasives < 1)
    throw Util::Error("--abrasives must be a positive count", {}, "the thesis's: 7");
  if (o.mode != "SemiFree" && o.mode != "Bound" && o.mode != "Free")
    throw Util::Error("unknown abrasive mode '" + o.mode + "'", {}, "semi-free, bound or free");
  if (!positive(o.duration)) throw Util::Error("--duration must be positive (s)", {}, "e.g. 1e-3");
  if (!(o.timeStepRatio > 0. && o.timeStepRatio < 1.))
    throw Util::Error("the time-step ratio must lie in (0, 1)", {}, "k = 2 pi: 0.159");
}

// Places n discs of radius r at random in the periodic cell [x0, x0 + lx) x [z0, z0 + lz),
// none overlapping another (nearest images); Util::Error when they do not fit.
std::vector<Eigen::Vector2d> PlaceAbrasives(long n, double r, const DEM::PeriodicBox& box,
                                            std::uint64_t seed) {
  const double lx = box.length[X], lz = box.length[Z];
  const double coverage = static_cast<double>(n) * M_PI * r * r / (lx * lz);
  const std::string hint = "lower the concentration (or --abrasives), or use smaller abrasives "
                           "or a larger block: one layer holds at most a coverage of " +
                           std::to_string(JammingCoverage) + " placed at random";
  if (coverage > JammingCoverage || 2. * r >= std::min(lx, lz))
    throw Util::Error(std::to_string(n) + " abrasives of radius " + std::to_string(r) +
                          " m do not fit one layer of the " + std::to_string(lx) + " x " +
                          std::to_string(lz) + " m block (coverage " + std::to_string(coverage) + ")",
                      {}, hint);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(0., 1.);
  std::vector<Eigen::Vector2d> placed;
  for (long attempt = 0; static_cast<long>(placed.size()) < n; ++attempt) {
    if (attempt > 100000 * n)
      throw Util::Error("could not place " + std::to_string(n) + " abrasives in one layer", {}, hint);
    const Eigen::Vector2d p(box.lower[X] + u(random) * lx, box.lower[Z] + u(random) * lz);
    const bool free = std::all_of(placed.begin(), placed.end(), [&](const Eigen::Vector2d& q) {
      return std::hypot(box.Reduce(X, p.x() - q.x()), box.Reduce(Z, p.y() - q.y())) > 2.02 * r;
    });
    if (free) placed.push_back(p);
  }
  return placed;
}

std::string Number(double v) { return Util::Json::Number(v); }

} // namespace

double LappingScene::ToolSpeedOfRpm(double rpm) { return ToolRadius * rpm * 2. * M_PI / 60.; }

long LappingScene::AbrasiveCount(double concentration, double radius, double lx, double lz) {
  const double slurry = 2. * lx * lz * radius, abrasive = 4. / 3. * M_PI * std::pow(radius, 3);
  return std::lround(concentration * slurry / abrasive);
}

LappingScene LappingScene::Build(const DEM::DiscreteDomain& block, const SceneOptions& o) {
  CheckOptions(o);
  LappingScene s;
  s.domain = block;
  DEM::DiscreteDomain& d = s.domain;
  DEM::ElementArrays& e = d.Elements();
  const DEM::PeriodicBox box = d.Periodicity();
  const double r = o.abrasiveRadius;
  s.abrasives = o.abrasives ? *o.abrasives
                            : AbrasiveCount(o.concentration.value_or(0.06), r, box.length[X],
                                            box.length[Z]);
  if (s.abrasives < 1)
    throw Util::Error("the concentration gives no abrasive (eq 4.18 rounds to 0)", {},
                      "raise --concentration or give --abrasives N");
  // The block on the abrasives: its lowest point at 2 R_ab, the abrasives' centres at R_ab on
  // the tool plane Y = 0 (GAP-19: the held height, docs/decisions.md "Lapping scene").
  double lowest = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < e.Size(); ++i) lowest = std::min(lowest, e.position.y[i] - e.radius[i]);
  for (std::uint32_t i = 0; i < e.Size(); ++i) e.position.y[i] += 2. * r - lowest;
  const std::vector<std::uint32_t> blockMembers = d.GetElementSet("Block").Items();
  s.stabilityLimit = DEM::CriticalTimeStep::EstimateStabilityLimit(d).criticalStep; // the block
  const std::uint16_t alumina = d.AddMaterial({"alumina", AbrasiveYoung, AbrasivePoisson, AbrasiveDensity});
  DEM::ElementSet& abrasive = d.CreateElementSet("Abrasive");
  for (const Eigen::Vector2d& p : PlaceAbrasives(s.abrasives, r, box, o.seed)) {
    const std::uint32_t i = d.AddSphere({p.x(), r, p.y()}, r, AbrasiveDensity);
    d.SetMaterial(i, alumina);
    abrasive.Add(i);
  }
  const std::uint32_t tool = d.AddPlane({0., 0., 0.}, {0., 1., 0.});
  d.SetMaterial(tool, d.AddMaterial({"cast iron", ToolYoung, ToolPoisson, ToolDensity}));
  d.CreateElementSet("Tool").Add(tool);
  double meanRadius = 0.;
  for (const std::uint32_t i : blockMembers) meanRadius += e.radius[i];
  meanRadius /= static_cast<double>(blockMembers.size());
  s.elementRadius = meanRadius;
  DEM::ElementSet& surface = d.CreateElementSet("AbradedSurface");
  for (const std::uint32_t i :
       DEM::ExternalSurface::Find(d, blockMembers, -Eigen::Vector3d::UnitY(), meanRadius))
    surface.Add(i);
  d.ResetReferenceState();

  s.timeStep = o.timeStepRatio * DEM::CriticalTimeStep::PerInteraction(d); // eq 4.13
  s.iterations = static_cast<long>(std::ceil(o.duration / s.timeStep));
  const auto every = [&](double interval) {
    return std::max(1L, std::lround(interval / s.timeStep));
  };
  const double mass = o.preloadForce ? 0. : o.preloadMass.value_or(1.6);
  const std::string mode = o.mode;
  s.parameters = {
      {"iterations", std::to_string(s.iterations)},
      {"dt", Number(s.timeStep)},
      {"preload_mass", Number(mass)},
      {"sample_radius", Number(mass > 0. ? o.sampleRadius : 0.)},
      {"preload_force", Number(o.preloadForce.value_or(0.))},
      {"tool_speed", Number(o.toolSpeed)},
      {"abrasive_mode", mode},
      {"top_wall_rigid", o.rigidWall ? "yes" : "no"},
      {"silica_young", Number(e.materials.at(e.material[blockMembers.front()] - 1u).youngModulus)},
      {"viscosity", Number(o.viscosity)},
      {"sensor_every", std::to_string(every(o.sensorInterval))},
      {"damage_every", std::to_string(every(o.damageInterval))},
      {"frame_every", std::to_string(o.frames > 0 ? std::max(1L, s.iterations / o.frames)
                                                  : s.iterations + 1)},
  };
  return s;
}

} // namespace Lapping
