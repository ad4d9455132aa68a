// MeasureSubsurfaceDamage: the subsurface damage of the lapping block as the run goes (thesis
// §4.4.1, eqs 4.19-4.22; docs/decisions.md "Subsurface damage"): at each call, the block (the
// largest bonded cluster of the set Among), its abraded surface seen from the tool (-Y), the
// depth of every micro-crack under it (DEM::SubsurfaceDamage: the surface as a profilometer ball
// of ProbeRatio mean radii finds it) and their profile (histogram in
// bins of BinWidth, exponential fits, c90: DEM::DamageProfile). One tab-separated row per call
// in OutDir/File, so c90, the roughness and the crack count are known against time; the cracks
// (position, depth) and the surface nodes (position, height) of the last call are rewritten
// atomically in OutDir/<Name>Cracks.txt and <Name>Surface.txt. Results: damage_* of the last
// call. The block must be periodic along X and Z (the lapping block). Cost per call: O(N + M).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/Plugins/TableFile.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DamageProfile.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/SubsurfaceDamage.hpp"
#include "GranOO/Util/AtomicFile.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Among", "string", "Global", "", "Id of the element set of the block (silica and its wear)"},
    {"File", "string", "Damage.txt", "", "output file name, in OutDir (one row per call)"},
    {"Name", "string", "Damage", "", "prefix of the last call's crack and surface files"},
    {"BinWidth", "double", "2.5e-6", "m", "width of the depth histogram's bins (thesis: 2.5 um)"},
    {"Spacing", "double", "0", "m", "step of the surface grid (0: the block's mean radius)"},
    {"ProbeRatio", "double", "1", "",
     "radius of the profilometer ball that finds the surface, in mean radii (0: lines)"},
};

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

class MeasureSubsurfaceDamage final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    among_ = ReadString(element, attributeSpecs, "Among");
    fileName_ = ReadFilePrefix(element, attributeSpecs, "File");
    name_ = ReadFilePrefix(element, attributeSpecs, "Name");
    binWidth_ = ReadDouble(element, attributeSpecs, "BinWidth");
    Require(binWidth_ > 0. && std::isfinite(binWidth_), element, "BinWidth",
            "the bin width must be positive", "the thesis's: BinWidth=\"2.5e-6\"");
    spacing_ = ReadDouble(element, attributeSpecs, "Spacing");
    Require(spacing_ >= 0. && std::isfinite(spacing_), element, "Spacing",
            "the spacing must be 0 (the mean radius) or positive", "in m");
    probeRatio_ = ReadDouble(element, attributeSpecs, "ProbeRatio");
    Require(probeRatio_ >= 0. && std::isfinite(probeRatio_), element, "ProbeRatio",
            "the probe ratio must be 0 or positive", "1: a ball of the mean radius");
    where_ = element.Where("Among");
  }

  void Init(DEM::ComputeProblem& problem) override {
    file_.Create(problem.OutputPath(fileName_),
                 "Iteration[-]\tTime[s]\tBlock[-]\tCracks[-]\tClipped[-]\tSurfaceHeight[m]\t"
                 "Rms[m]\tPv[m]\tA[-]\tB[1/m]\tRSquared[-]\tBLikelihood[1/m]\tC90[m]\t"
                 "C90Likelihood[m]\tC90Empirical[m]\tMeanDepth[m]\n");
  }

  void SaveState(DEM::StateRecord& state) const override { file_.SaveSize(state, "file"); }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    file_.Reopen(problem.OutputPath(fileName_), state, "file");
  }

  void Run(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    const std::vector<std::uint32_t> members = ElementIndices(domain, among_);
    DEM::SubsurfaceDamage damage;
    try {
      const double radius = MeanSphereRadius(domain, members);
      damage = DEM::SubsurfaceDamage::Measure(domain, members, spacing_ > 0. ? spacing_ : radius,
                                              probeRatio_ * radius);
    } catch (const Util::Error& error) {
      throw Util::Error(error.Message(), where_, error.Hint());
    }
    const DEM::DamageProfile p = DEM::DamageProfile::Of(damage.Depths(), binWidth_);
    file_.Print("%lld\t%.17g\t%zu\t%zu\t%zu", static_cast<long long>(domain.iteration),
                domain.time, damage.BlockElements(), damage.Cracks().size(),
                damage.ClippedCracks());
    for (const double v : {damage.MeanHeight(), damage.Rms(), damage.PeakToValley(), p.a, p.b,
                           p.rSquared, p.bLikelihood, p.c90, p.c90Likelihood, p.c90Empirical,
                           p.meanDepth})
      file_.Print("\t%.17g", v);
    file_.Write("\n");
    file_.Flush();
    WriteLastState(problem, damage);
    problem.SetResult("damage_cracks", static_cast<double>(damage.Cracks().size()));
    problem.SetResult("damage_rms", damage.Rms());
    problem.SetResult("damage_pv", damage.PeakToValley());
    if (std::isfinite(p.c90)) problem.SetResult("damage_c90", p.c90);
  }

private:
  void WriteLastState(const DEM::ComputeProblem& problem, const DEM::SubsurfaceDamage& damage) const {
    std::string cracks = "Bond[-]\tPositionX[m]\tPositionY[m]\tPositionZ[m]\tDepth[m]\n";
    for (const DEM::SubsurfaceDamage::Crack& c : damage.Cracks())
      cracks += std::to_string(c.bond) + "\t" + Number(c.position.x()) + "\t" +
                Number(c.position.y()) + "\t" + Number(c.position.z()) + "\t" + Number(c.depth) + "\n";
    Util::WriteFileAtomically(problem.OutputPath(name_ + "Cracks.txt"), cracks, false);
    const DEM::SubsurfaceDamage::Grid& g = damage.SurfaceGrid();
    std::string surface = "PositionX[m]\tPositionZ[m]\tHeight[m]\n";
    for (long kz = 0; kz < g.countZ; ++kz)
      for (long kx = 0; kx < g.countX; ++kx)
        surface += Number(g.lowerX + kx * g.stepX) + "\t" + Number(g.lowerZ + kz * g.stepZ) + "\t" +
                   Number(damage.NodeHeights()[static_cast<std::size_t>(kz * g.countX + kx)]) + "\n";
    Util::WriteFileAtomically(problem.OutputPath(name_ + "Surface.txt"), surface, false);
  }

  std::string among_, fileName_, name_;
  double binWidth_ = 2.5e-6, spacing_ = 0., probeRatio_ = 1.;
  Util::SourceLocation where_;
  TableFile file_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(MeasureSubsurfaceDamage, "MeasureSubsurfaceDamage", ({}),
                       "The lapping block's subsurface damage at each call: abraded surface, "
                       "crack depths, their histogram, exponential fits and c90 (thesis "
                       "§4.4.1, eqs 4.19-4.22), one row per call in a tab-separated file",
                       (attributeSpecs))

} // namespace Plugins
