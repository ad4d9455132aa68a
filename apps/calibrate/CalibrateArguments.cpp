#include "CalibrateArguments.hpp"

#include "GranOO/Util/Error.hpp"

namespace Calibrate {

namespace {

void Require(bool ok, const std::string& message, const std::string& hint) {
  if (!ok) throw Util::Error(message, {}, hint);
}

double BendingSection(const Util::CommandLine& a) {
  const double x = a.Number("--bending-section", 0.);
  Require(x >= 0. && x <= 1., "--bending-section must lie in [0, 1]",
          "0 reads the bending moment at mid-span (the thesis), 1 at the ends");
  return x;
}

double MicroPoissonRatio(const Util::CommandLine& a) {
  const double nu = a.Number("--micro-poisson", 0.3);
  Require(nu > -1. && nu <= 0.5, "--micro-poisson must lie in (-1, 0.5]",
          "the thesis fixes 0.3 (thesis §3.4.2)");
  return nu;
}

} // namespace

Util::CommandLine ParseArguments(int argc, char* argv[]) {
  return Util::CommandLine(
      "granoo-calibrate",
      {{"--sample", 1},   {"--young", 1},   {"--poisson", 1},       {"--density", 1},
       {"--strength", 1}, {"--out", 1},     {"--threads", 1},       {"--quick", 0},
       {"--quiet", 0},    {"--help", 0},    {"--micro-poisson", 1}, {"--radius-range", 2},
       {"--ends", 1},     {"--measure", 2}, {"--micro-strength", 1},
       {"--bending-section", 1}, {"--refinements", 1}},
      argc, argv);
}

Targets TargetsOf(const Util::CommandLine& a) {
  Targets targets;
  targets.youngModulus = a.Number("--young");
  targets.poissonRatio = a.Number("--poisson");
  targets.density = a.Number("--density");
  targets.failureStress = a.Number("--strength");
  Require(targets.youngModulus > 0., "--young must be positive (Pa)", "silica: 72.5e9");
  Require(targets.poissonRatio > -1. && targets.poissonRatio < 0.5,
          "--poisson must lie in (-1, 0.5)", "silica: 0.17");
  Require(targets.density > 0., "--density must be positive (kg/m^3)", "silica: 2201");
  Require(targets.failureStress > 0., "--strength must be positive (Pa)", "silica: 50e6");
  return targets;
}

Settings SettingsOf(const Util::CommandLine& a, int cores) {
  Settings settings;
  settings.quick = a.Has("--quick");
  settings.threads = a.Threads(cores);
  settings.microPoissonRatio = MicroPoissonRatio(a);
  settings.bendingSection = BendingSection(a);
  settings.refinements = static_cast<int>(a.Integer("--refinements", 8, 0, 1000));
  settings.radiusRatioMin = a.Number("--radius-range", 0.3, 0);
  settings.radiusRatioMax = a.Number("--radius-range", 1.0, 1);
  Require(settings.radiusRatioMin > 0. && settings.radiusRatioMax > settings.radiusRatioMin,
          "--radius-range needs 0 < A < B", "the default is 0.3 1.0");
  return settings;
}

ElasticEnds EndsOf(const Util::CommandLine& a) {
  if (!a.Has("--ends")) return ElasticEnds::Frictionless;
  const std::string ends = a.Text("--ends");
  if (ends == "clamped-plate") return ElasticEnds::ClampedPlate;
  if (ends == "clamped-force") return ElasticEnds::ClampedForce;
  if (ends == "frictionless") return ElasticEnds::Frictionless;
  throw Util::Error("--ends: unknown supports '" + ends + "'", {},
                    "use clamped-plate, clamped-force or frictionless");
}

std::string OutOf(const Util::CommandLine& a) {
  const std::string out = a.Text("--out");
  Require(out.find('\'') == std::string::npos, "--out must not contain a quote (')",
          "choose another directory name");
  return out;
}

MicroParameters MeasuredOf(const Util::CommandLine& a) {
  MicroParameters micro;
  micro.youngModulus = a.Number("--measure", std::nullopt, 0);
  micro.radiusRatio = a.Number("--measure", std::nullopt, 1);
  micro.poissonRatio = MicroPoissonRatio(a);
  micro.bendingSection = BendingSection(a);
  Require(micro.youngModulus > 0. && micro.radiusRatio > 0.,
          "--measure needs a positive E_MU [Pa] and R_MU", "e.g. --measure 2.8e11 0.65");
  if (a.Has("--micro-strength")) {
    micro.failureStress = a.Number("--micro-strength");
    Require(micro.failureStress > 0., "--micro-strength must be positive (Pa)", "e.g. 2.4e8");
  }
  return micro;
}

} // namespace Calibrate
