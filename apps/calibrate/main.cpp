// granoo-calibrate: the micro parameters of the beam bonds that give a cooked sample target
// macroscopic properties, by the thesis's three-step procedure (thesis §3.4.2-3.4.3, §3.5,
// §3.6.3) on static tests. See Calibration.hpp and docs/calibration.md.
#include "Calibration.hpp"
#include "CalibrationReport.hpp"
#include "SampleTests.hpp"

#include "GranOO/Util/CommandLine.hpp"
#include "GranOO/Util/Error.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include <unistd.h>

namespace {

const char* Usage =
    "usage: granoo-calibrate --sample FILE.gdd --young E --poisson NU --density RHO\n"
    "                        --strength SIGMA --out DIR [--threads T] [--quick]\n"
    "       granoo-calibrate --sample FILE.gdd --measure E_MU R_MU [--ends ENDS]\n"
    "                        [--micro-strength SIGMA_MU]\n"
    "\n"
    "Finds the beam parameters (E_mu, r~_mu, sigma_mu_f; nu_mu fixed) and the element density\n"
    "rho_mu that give the cooked sample FILE.gdd, a cylinder or a box along X ('cooker\n"
    "cylinder', 'cooker box'), the macroscopic Young's modulus E [Pa], Poisson's ratio NU,\n"
    "density RHO\n"
    "[kg/m^3] and tensile strength SIGMA [Pa], by the three steps of thesis §3.4-3.6: nu_M\n"
    "depends on r~_mu only (sweep then inverse interpolation), E_M is linear in E_mu (scaling),\n"
    "rho_mu = RHO / f (eq 3.14), sigma_Mf is proportional to sigma_mu_f (scaling), each checked\n"
    "by a run. The tests are solved statically (SolveStatic's solver). E_M and nu_M are those\n"
    "of the gauge section, the middle of the sample as an extensometer measures it; those of\n"
    "the whole length (eqs 3.11-3.12) are reported beside them. With --measure, only the\n"
    "elastic test of the beams E_MU [Pa], R_MU (radius ratio) and --micro-poisson on FILE.gdd,\n"
    "and with --micro-strength the rupture test of beams of threshold SIGMA_MU [Pa].\n"
    "\n"
    "Options:\n"
    "  --threads T          independent runs in parallel (default: all cores); the result does\n"
    "                       not depend on T\n"
    "  --quick              fewer runs and looser tolerances (CI checks of the pipeline)\n"
    "  --micro-poisson NU   the fixed beam Poisson's ratio (default 0.3, thesis §3.4.2)\n"
    "  --radius-range A B   search bounds of r~_mu (default 0.3 1.0, the range of the\n"
    "                       thesis's parametric study)\n"
    "  --ends ENDS          supports of the elastic test: frictionless (default: both faces\n"
    "                       moved along X only, free to contract), clamped-plate (xMin\n"
    "                       clamped, xMax pulled through a rigid plate) or clamped-force (xMin\n"
    "                       clamped, equal forces on xMax)\n"
    "  --bending-section X  where the beams' failure criterion reads the bending moment: 0\n"
    "                       (default) at mid-span as the thesis (eq 3.23), 1 at the ends, the\n"
    "                       largest moment of the span; the Beam law's BendingSection\n"
    "  --refinements N      runs of the nu_M refinement after the sweep at most (default 8)\n"
    "  --quiet              no progress lines\n"
    "\n"
    "Writes DIR/calibration.json (young_modulus, poisson_ratio, radius_ratio, density,\n"
    "failure_stress, bending_section, measured, targets), DIR/beams.xml (the\n"
    "ConvertBondToBeam and SetDensity lines), DIR/parameters.txt (the same as 'granoo run'\n"
    "-D options), DIR/runs.csv, DIR/report.md and the plots DIR/young.png, poisson.png,\n"
    "strength.png.\n"
    "\n"
    "Exit status: 0 when every step met its tolerance (nu_M within 1e-4, E_M 0.02 %, sigma_Mf\n"
    "0.2 %; with --quick 5e-4, 0.02 %, 1 %); 3 when one missed it after its runs (the files\n"
    "are written, calibration.json says \"converged\": false, and each miss is printed with\n"
    "what to try); 1 on bad input or a failed run.\n";

using Arguments = Util::CommandLine;

Arguments Parse(int argc, char* argv[]) {
  return Arguments("granoo-calibrate",
                   {{"--sample", 1},   {"--young", 1},   {"--poisson", 1},       {"--density", 1},
                    {"--strength", 1}, {"--out", 1},     {"--threads", 1},       {"--quick", 0},
                    {"--quiet", 0},    {"--help", 0},    {"--micro-poisson", 1}, {"--radius-range", 2},
                    {"--ends", 1},     {"--measure", 2}, {"--micro-strength", 1},
                    {"--bending-section", 1}, {"--refinements", 1}},
                   argc, argv);
}

void Require(bool ok, const std::string& message, const std::string& hint) {
  if (!ok) throw Util::Error(message, {}, hint);
}

double BendingSection(const Arguments& a) {
  const double x = a.Number("--bending-section", 0.);
  Require(x >= 0. && x <= 1., "--bending-section must lie in [0, 1]",
          "0 reads the bending moment at mid-span (the thesis), 1 at the ends");
  return x;
}

Calibrate::ElasticEnds EndsOf(const Arguments& a) {
  if (!a.Has("--ends")) return Calibrate::ElasticEnds::Frictionless;
  const std::string ends = a.Text("--ends");
  if (ends == "clamped-plate") return Calibrate::ElasticEnds::ClampedPlate;
  if (ends == "clamped-force") return Calibrate::ElasticEnds::ClampedForce;
  if (ends == "frictionless") return Calibrate::ElasticEnds::Frictionless;
  throw Util::Error("--ends: unknown supports '" + ends + "'", {},
                    "use clamped-plate, clamped-force or frictionless");
}

// --measure: the elastic test alone, gauge section and whole length.
int Measure(const Arguments& a, const Calibrate::SampleTests& tests) {
  Calibrate::MicroParameters micro;
  micro.youngModulus = a.Number("--measure", std::nullopt, 0);
  micro.radiusRatio = a.Number("--measure", std::nullopt, 1);
  micro.poissonRatio = a.Number("--micro-poisson", 0.3);
  micro.bendingSection = BendingSection(a);
  Require(micro.youngModulus > 0. && micro.radiusRatio > 0.,
          "--measure needs a positive E_MU [Pa] and R_MU", "e.g. --measure 2.8e11 0.65");
  const Calibrate::ElasticResponse r = tests.Elastic(micro);
  std::cout << "gauge section: E_M = " << r.youngModulus << " Pa, nu_M = " << r.poissonRatio
            << "\nwhole length (eqs 3.11-3.12): E_M = " << r.wholeYoungModulus
            << " Pa, nu_M = " << r.wholePoissonRatio << '\n';
  if (!a.Has("--micro-strength")) return 0;
  micro.failureStress = a.Number("--micro-strength");
  Require(micro.failureStress > 0., "--micro-strength must be positive (Pa)", "e.g. 2.4e8");
  const Calibrate::StrengthResponse s = tests.Strength(micro);
  std::cout << "strength: sigma_Mf = " << s.failureStress << " Pa, crack started at x/L0 = "
            << s.crackStart << " (" << s.crackStartDepth << " D from the nearer face)\n";
  return 0;
}

int Cores() {
  const unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

} // namespace

int main(int argc, char* argv[]) {
  // Runs end with OpenMP barriers; with the default active wait policy an idle thread spins on
  // a shared machine (see apps/cooker/main.cpp): restart once with the passive policy.
  if (!std::getenv("OMP_WAIT_POLICY") && setenv("OMP_WAIT_POLICY", "PASSIVE", 1) == 0)
    execv("/proc/self/exe", argv);
  try {
    const Arguments a = Parse(argc, argv);
    if (a.Has("--help") || argc < 2) {
      std::cout << Usage;
      return argc < 2 ? 1 : 0;
    }
    if (a.Has("--measure"))
      return Measure(a, Calibrate::SampleTests(a.Text("--sample"), EndsOf(a)));
    Calibrate::Targets targets;
    targets.youngModulus = a.Number("--young");
    targets.poissonRatio = a.Number("--poisson");
    targets.density = a.Number("--density");
    targets.failureStress = a.Number("--strength");
    Require(targets.youngModulus > 0., "--young must be positive (Pa)", "silica: 72.5e9");
    Require(targets.poissonRatio > -1. && targets.poissonRatio < 0.5,
            "--poisson must lie in (-1, 0.5)", "silica: 0.17");
    Require(targets.density > 0., "--density must be positive (kg/m^3)", "silica: 2201");
    Require(targets.failureStress > 0., "--strength must be positive (Pa)", "silica: 50e6");
    Calibrate::Settings settings;
    settings.quick = a.Has("--quick");
    settings.threads = a.Threads(Cores());
    settings.microPoissonRatio = a.Number("--micro-poisson", 0.3);
    settings.bendingSection = BendingSection(a);
    Require(settings.microPoissonRatio > -1. && settings.microPoissonRatio <= 0.5,
            "--micro-poisson must lie in (-1, 0.5]", "the thesis fixes 0.3 (thesis §3.4.2)");
    settings.refinements = static_cast<int>(a.Integer("--refinements", 8, 0, 1000));
    settings.radiusRatioMin = a.Number("--radius-range", 0.3, 0);
    settings.radiusRatioMax = a.Number("--radius-range", 1.0, 1);
    Require(settings.radiusRatioMin > 0. && settings.radiusRatioMax > settings.radiusRatioMin,
            "--radius-range needs 0 < A < B", "the default is 0.3 1.0");
    const std::string out = a.Text("--out");
    Require(out.find('\'') == std::string::npos, "--out must not contain a quote (')",
            "choose another directory name");
    const std::string samplePath = a.Text("--sample");
#ifdef _OPENMP
    omp_set_max_active_levels(1); // runs in parallel, each single-threaded inside
#endif
    const bool quiet = a.Has("--quiet");
    const Calibrate::SampleTests tests(samplePath, EndsOf(a));
    if (!quiet)
      std::cerr << "granoo-calibrate: " << tests.ElementCount() << " elements, "
                << tests.BondCount() << " bonds, " << settings.threads << " thread(s)"
                << (settings.quick ? ", quick" : "") << '\n';
    Calibrate::Calibration calibration(tests, targets, settings, [quiet](const std::string& line) {
      if (!quiet) std::cerr << "  " << line << std::endl;
    });
    const Calibrate::Outcome outcome = calibration.Execute();
    Calibrate::WriteReport(out, {samplePath, &tests, targets, settings, &outcome});
    std::cout << "E_mu = " << outcome.micro.youngModulus << " Pa, nu_mu = "
              << outcome.micro.poissonRatio << ", r~_mu = " << outcome.micro.radiusRatio
              << ", rho_mu = " << outcome.density << " kg/m^3, sigma_mu_f = "
              << outcome.micro.failureStress << " Pa\n"
              << "measured: E_M = " << outcome.elastic.youngModulus
              << " Pa, nu_M = " << outcome.elastic.poissonRatio
              << ", sigma_Mf = " << outcome.strength.failureStress << " Pa (" << outcome.seconds
              << " s)\n-> " << out << "/calibration.json\n";
    for (const Calibrate::Miss& miss : outcome.misses)
      std::cerr << "granoo-calibrate: error: "
                << Util::Error(Calibrate::MissText(miss), {}, miss.advice).what() << '\n';
    return outcome.misses.empty() ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "granoo-calibrate: error: " << e.what() << '\n';
    return 1;
  }
}
