#include "LappingBlock.hpp"

#include "CompactionCooker.hpp"

#include "GranOO/Util/Error.hpp"

#include <cmath>
#include <cstdio>

namespace Lapping {

namespace {

CookOptions Options(const BlockOptions& b, long count) {
  CookOptions o;
  o.shape = Container::Kind::Box;
  o.size = LappingBlock::Extent(b);
  o.periodic = {true, false, true};
  o.count = count;
  o.dispersion = b.dispersion;
  o.seed = b.seed;
  o.method = CookOptions::Method::Growth;
  o.surface = CookOptions::Surface::Walls;
  return o;
}

} // namespace

Eigen::Vector3d LappingBlock::Extent(const BlockOptions& b) {
  const double width = b.width > 0. ? b.width : b.size;
  return {width, b.size, width};
}

long LappingBlock::ElementCount(const BlockOptions& b) {
  if (!(b.size > 0.) || !std::isfinite(b.size))
    throw Util::Error("--size must be a positive length in m", {}, "the thesis's: --size 150e-6");
  if (!(b.width >= 0.) || !std::isfinite(b.width))
    throw Util::Error("--width must be a positive length in m", {},
                      "e.g. --width 300e-6 for a block twice the thesis's along X and Z");
  if (!(b.radius > 0.) || !(b.radius < Extent(b).minCoeff() / 8.))
    throw Util::Error("--radius must be positive and below an eighth of --size and --width", {},
                      "the thesis's: --radius 4.7e-6 in a 150e-6 block");
  if (!(b.beamDamping >= 0. && b.beamDamping < 1.))
    throw Util::Error("--beam-damping must lie in [0, 1)", {}, "thesis Table 4.3: 0.01");
  if (!(b.dispersion >= 0. && b.dispersion <= 1.))
    throw Util::Error("--dispersion must lie in [0, 1] (thesis eq 3.6)", {}, "e.g. 0.25");
  // N such that the cooker's mean radius for N is the one asked: its volume fraction depends
  // weakly on N (the wall layers), so a few fixed-point steps from the bulk estimate.
  double count = 0.63 * Extent(b).prod() /
                 (4. / 3. * M_PI * std::pow(b.radius, 3) * (1. + b.dispersion * b.dispersion / 4.));
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", count);
  CompactionCooker::RequireMemory(count, text);
  for (int it = 0; it < 5; ++it)
    count *= std::pow(CompactionCooker::MeanRadius(Options(b, std::lround(count))) / b.radius, 3);
  return std::lround(count);
}

DEM::DiscreteDomain LappingBlock::Cook(const BlockOptions& b, const MicroParameters& micro) {
  DEM::DiscreteDomain d = CompactionCooker::Cook(Options(b, ElementCount(b))).domain;
  for (std::uint32_t k = 0; k < d.BondCount(); ++k)
    d.SetBondLaw(k, "Beam", {micro.youngModulus, micro.radiusRatio, micro.poissonRatio,
                             micro.failureStress, b.beamDamping, micro.bendingSection});
  const std::uint16_t silica = d.AddMaterial(
      {"silica", micro.macroYoungModulus, micro.macroPoissonRatio, micro.density});
  DEM::ElementSet& all = d.CreateElementSet("Silica");
  DEM::ElementSet& block = d.CreateElementSet("Block");
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) {
    d.SetMaterial(i, silica); // its density is rho_mu (eq 3.14)
    all.Add(i), block.Add(i);
  }
  d.CreateElementSet("Wear");
  DEM::ElementSet& top = d.CreateElementSet("TopWall");
  for (const std::uint32_t i : d.GetElementSet("yMax")) top.Add(i);
  DEM::ElementSet& bottom = d.CreateElementSet("Bottom");
  for (const std::uint32_t i : d.GetElementSet("yMin")) bottom.Add(i);
  d.ResetReferenceState();
  return d;
}

void LappingBlock::CheckBlock(const DEM::DiscreteDomain& block, const std::string& path) {
  const DEM::PeriodicBox& box = block.Periodicity();
  if (!box.periodic[0] || !box.periodic[2] || box.periodic[1])
    throw Util::Error("'" + path + "' is not a lapping block: it must be periodic along X and Z "
                      "and not along Y (its periodicity: '" + box.Axes() + "')",
                      {}, "cook one with 'granoo-lapping block --out block.gdd'");
  for (const char* set : {"Silica", "Block", "Wear", "TopWall"})
    if (!block.HasElementSet(set))
      throw Util::Error("'" + path + "' is not a lapping block: it has no element set '" + set + "'",
                        {}, "cook one with 'granoo-lapping block --out block.gdd'");
}

} // namespace Lapping
