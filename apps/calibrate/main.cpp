// granoo-calibrate: the micro parameters of the beam bonds that give a cooked sample target
// macroscopic properties, by the thesis's three-step procedure (thesis §3.4.2-3.4.3, §3.5,
// §3.6.3) on static tests. See Calibration.hpp and docs/calibration.md.
#include "Calibration.hpp"
#include "CalibrateArguments.hpp"
#include "CalibrationReport.hpp"
#include "SampleTests.hpp"

#include "GranOO/Cluster/Ranks.hpp"
#include "GranOO/Util/CommandLine.hpp"
#include "GranOO/Util/Error.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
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
    "                       not depend on T. Under 'mpirun -np N' the runs of each step are\n"
    "                       shared among the N ranks, T on each (default: the machine's cores\n"
    "                       over its ranks), with the same result\n"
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

// --measure: the elastic test alone, gauge section and whole length.
int Measure(Calibrate::MicroParameters micro, const Calibrate::SampleTests& tests) {
  const double strength = micro.failureStress;
  micro.failureStress = 0.;
  const Calibrate::ElasticResponse r = tests.Elastic(micro);
  std::cout << "gauge section: E_M = " << r.youngModulus << " Pa, nu_M = " << r.poissonRatio
            << "\nwhole length (eqs 3.11-3.12): E_M = " << r.wholeYoungModulus
            << " Pa, nu_M = " << r.wholePoissonRatio << '\n';
  if (strength == 0.) return 0;
  micro.failureStress = strength;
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
  const Cluster::Ranks ranks(argc, argv);
  try {
    const Arguments a = Calibrate::ParseArguments(argc, argv);
    if (a.Has("--help") || argc < 2) {
      std::cout << Usage;
      return argc < 2 ? 1 : 0;
    }
    if (a.Has("--measure")) { // every value checked before the sample is read
      if (!ranks.Root()) return 0; // one test: the root's
      const Calibrate::MicroParameters micro = Calibrate::MeasuredOf(a);
      return Measure(micro, Calibrate::SampleTests(a.Text("--sample"), Calibrate::EndsOf(a)));
    }
    const Calibrate::Targets targets = Calibrate::TargetsOf(a);
    // Under mpirun the ranks of a machine share its cores.
    Calibrate::Settings settings =
        Calibrate::SettingsOf(a, std::max(1, Cores() / ranks.LocalSize()));
    settings.ranks = ranks.Size();
    const std::string out = Calibrate::OutOf(a);
    const std::string samplePath = a.Text("--sample");
#ifdef _OPENMP
    omp_set_max_active_levels(1); // runs in parallel, each single-threaded inside
#endif
    const bool quiet = a.Has("--quiet") || !ranks.Root(); // the root speaks and writes
    const Calibrate::SampleTests tests(samplePath, Calibrate::EndsOf(a));
    if (!quiet)
      std::cerr << "granoo-calibrate: " << tests.ElementCount() << " elements, "
                << tests.BondCount() << " bonds, " << settings.threads << " thread(s)"
                << (settings.ranks > 1 ? " on each of " + std::to_string(settings.ranks) + " ranks"
                                       : std::string())
                << (settings.quick ? ", quick" : "") << '\n';
    Calibrate::Calibration calibration(tests, targets, settings, ranks,
                                       [quiet](const std::string& line) {
                                         if (!quiet) std::cerr << "  " << line << std::endl;
                                       });
    const Calibrate::Outcome outcome = calibration.Execute();
    if (!ranks.Root()) return outcome.misses.empty() ? 0 : 3;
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
    ranks.Abort(1);
    return 1;
  }
}
