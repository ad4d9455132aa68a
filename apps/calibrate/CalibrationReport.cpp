#include "CalibrationReport.hpp"

#include "PlotScript.hpp"

#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/Json.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace Calibrate {

namespace {

using Util::Json;

std::string N(double v) { return Json::Number(v); }

std::string Percent(double measured, double target) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << 100. * (measured / target - 1.) << " %";
  return s.str();
}

std::string EndsText(ElasticEnds ends) {
  switch (ends) {
  case ElasticEnds::ClampedPlate: return "xMin clamped and xMax pulled through a rigid plate";
  case ElasticEnds::ClampedForce: return "xMin clamped and equal forces on xMax (eq 3.10)";
  case ElasticEnds::Frictionless: return "both faces moved along X only (frictionless plates)";
  }
  return "";
}

std::string CalibrationJson(const ReportInput& in) {
  const Outcome& o = *in.outcome;
  std::ostringstream j;
  j << "{\n"
    << "  \"young_modulus\": " << N(o.micro.youngModulus) << ",\n"
    << "  \"poisson_ratio\": " << N(o.micro.poissonRatio) << ",\n"
    << "  \"radius_ratio\": " << N(o.micro.radiusRatio) << ",\n"
    << "  \"density\": " << N(o.density) << ",\n"
    << "  \"failure_stress\": " << N(o.micro.failureStress) << ",\n"
    << "  \"bending_section\": " << N(o.micro.bendingSection) << ",\n"
    << "  \"measured\": {\"young_modulus\": " << N(o.elastic.youngModulus)
    << ", \"poisson_ratio\": " << N(o.elastic.poissonRatio)
    << ", \"whole_length_young_modulus\": " << N(o.elastic.wholeYoungModulus)
    << ", \"whole_length_poisson_ratio\": " << N(o.elastic.wholePoissonRatio)
    << ", \"failure_stress\": " << N(o.strength.failureStress)
    << ", \"crack_start\": " << N(o.strength.crackStart)
    << ", \"crack_start_depth\": " << N(o.strength.crackStartDepth)
    << ", \"density\": " << N(o.density * o.volumeFraction) << "},\n"
    << "  \"targets\": {\"young_modulus\": " << N(in.targets.youngModulus)
    << ", \"poisson_ratio\": " << N(in.targets.poissonRatio)
    << ", \"density\": " << N(in.targets.density)
    << ", \"failure_stress\": " << N(in.targets.failureStress) << "},\n"
    << "  \"volume_fraction\": " << N(o.volumeFraction) << ",\n"
    << "  \"linearity_error\": " << N(o.linearityError) << ",\n"
    << "  \"proportionality_error\": " << N(o.proportionalityError) << ",\n"
    << "  \"sample\": " << Json::String(in.samplePath) << ",\n"
    << "  \"elements\": " << in.tests->ElementCount() << ",\n"
    << "  \"bonds\": " << in.tests->BondCount() << ",\n"
    << "  \"runs\": " << o.runs.size() << ",\n"
    << "  \"quick\": " << (in.settings.quick ? "true" : "false") << ",\n"
    << "  \"threads\": " << in.settings.threads << ",\n"
    << "  \"ranks\": " << in.settings.ranks << ",\n"
    << "  \"wall_time_s\": " << N(o.seconds) << ",\n"
    << "  \"converged\": " << (o.misses.empty() ? "true" : "false") << ",\n"
    << "  \"misses\": [";
  for (std::size_t i = 0; i < o.misses.size(); ++i) {
    const Miss& m = o.misses[i];
    j << (i ? ", " : "") << "{\"step\": " << Json::String(m.step)
      << ", \"quantity\": " << Json::String(m.quantity) << ", \"reached\": " << N(m.reached)
      << ", \"wanted\": " << N(m.wanted) << ", \"tolerance\": " << N(m.tolerance)
      << ", \"relative\": " << (m.relative ? "true" : "false") << "}";
  }
  j << "]\n}\n";
  return j.str();
}


std::string BeamsXml(const Outcome& o) {
  std::ostringstream x;
  x << "<!-- granoo-calibrate: paste into <PreProcessing> (thesis §3.2, eq 3.14) -->\n"
    << "<PlugIn Id=\"ConvertBondToBeam\" Bond3DSet=\"Global\" YoungModulus=\""
    << N(o.micro.youngModulus) << "\" RadiusRatio=\"" << N(o.micro.radiusRatio)
    << "\" PoissonRatio=\"" << N(o.micro.poissonRatio) << "\" FailureStress=\""
    << N(o.micro.failureStress) << "\" BendingSection=\"" << N(o.micro.bendingSection)
    << "\"/>\n"
    << "<PlugIn Id=\"SetDensity\" Density=\"" << N(o.density) << "\"/>\n";
  return x.str();
}

// The -D options of an input that names its parameters young, poisson, radius_ratio, density
// and failure_stress, as examples/tension/Tension.inp and the calibration examples do.
std::string Parameters(const Outcome& o) {
  std::ostringstream p;
  p << "-D young=" << N(o.micro.youngModulus) << " -D poisson=" << N(o.micro.poissonRatio)
    << " -D radius_ratio=" << N(o.micro.radiusRatio) << " -D density=" << N(o.density)
    << " -D failure_stress=" << N(o.micro.failureStress) << "\n";
  return p.str();
}

std::string RunsCsv(const Outcome& o) {
  std::ostringstream c;
  c << "step,young_modulus_mu,poisson_ratio_mu,radius_ratio,failure_stress_mu,young_modulus_M,"
       "poisson_ratio_M,young_modulus_M_whole,poisson_ratio_M_whole,failure_stress_M,"
       "peak_strain,broken_at_peak,crack_start,crack_start_depth,seconds\n";
  for (const Run& r : o.runs)
    c << r.step << ',' << N(r.micro.youngModulus) << ',' << N(r.micro.poissonRatio) << ','
      << N(r.micro.radiusRatio) << ',' << N(r.micro.failureStress) << ','
      << N(r.step == "strength" ? NAN : r.elastic.youngModulus) << ','
      << N(r.step == "strength" ? NAN : r.elastic.poissonRatio) << ','
      << N(r.step == "strength" ? NAN : r.elastic.wholeYoungModulus) << ','
      << N(r.step == "strength" ? NAN : r.elastic.wholePoissonRatio) << ','
      << N(r.step == "strength" ? r.strength.failureStress : NAN) << ','
      << N(r.step == "strength" ? r.strength.peakStrain : NAN) << ',' << r.strength.brokenAtPeak
      << ',' << N(r.step == "strength" ? r.strength.crackStart : NAN) << ','
      << N(r.step == "strength" ? r.strength.crackStartDepth : NAN) << ',' << N(r.seconds)
      << '\n';
  return c.str();
}

std::string Misses(const Outcome& o) {
  if (o.misses.empty()) return "";
  std::string text = "## Not converged\n\n";
  for (const Miss& m : o.misses) text += "- " + MissText(m) + ". " + m.advice + ".\n";
  return text + "\n";
}

std::string ReportMarkdown(const ReportInput& in, bool plotted) {
  const Outcome& o = *in.outcome;
  std::ostringstream m;
  m << "# Calibration report (granoo-calibrate)\n\n"
    << "Sample: `" << in.samplePath << "`: " << in.tests->ElementCount() << " elements, "
    << in.tests->BondCount() << " bonds, equivalent "
    << (in.tests->Specimen().shape == DEM::TensionSpecimen::Shape::Box ? "box" : "cylinder")
    << " L0 = " << N(in.tests->Specimen().length) << " m, S0 = " << N(in.tests->Specimen().area)
    << " m^2 (eqs 3.8-3.9), volume fraction f = "
    << N(o.volumeFraction) << ".\n"
    << "Mode: " << (in.settings.quick ? "quick" : "full") << ", " << in.settings.threads
    << " thread(s)"
    << (in.settings.ranks > 1 ? " on each of " + std::to_string(in.settings.ranks) + " MPI ranks"
                              : std::string())
    << ", " << o.runs.size() << " runs, " << N(o.seconds) << " s.\n\n"
    << "Static tests (DEM::StaticSolver, docs/decisions.md \"Static solver\"): elastic tension "
       "by 1e-4 L0 with " << EndsText(in.tests->Ends()) << "; E_M and nu_M measured on the "
       "gauge section (docs/decisions.md \"Gauge section\"), those of the whole length "
       "(eqs 3.11-3.12) beside them; rupture tension with both faces displaced "
       "(eqs 3.24-3.27).\n\n"
    << "## Micro parameters\n\n"
    << "| Parameter | Value |\n|---|---|\n"
    << "| E_mu (YoungModulus) | " << N(o.micro.youngModulus) << " Pa |\n"
    << "| nu_mu (PoissonRatio, fixed) | " << N(o.micro.poissonRatio) << " |\n"
    << "| r~_mu (RadiusRatio) | " << N(o.micro.radiusRatio) << " |\n"
    << "| rho_mu (Density) = rho / f | " << N(o.density) << " kg/m^3 |\n"
    << "| sigma_mu_f (FailureStress) | " << N(o.micro.failureStress) << " Pa |\n\n"
    << "## Macroscopic values measured with them\n\n"
    << "| Property | Target | Measured | Difference |\n|---|---|---|---|\n"
    << "| E_M | " << N(in.targets.youngModulus) << " Pa | " << N(o.elastic.youngModulus)
    << " Pa | " << Percent(o.elastic.youngModulus, in.targets.youngModulus) << " |\n"
    << "| nu_M | " << N(in.targets.poissonRatio) << " | " << N(o.elastic.poissonRatio) << " | "
    << N(o.elastic.poissonRatio - in.targets.poissonRatio) << " (absolute) |\n"
    << "| E_M, whole length (eq 3.11) | " << N(in.targets.youngModulus) << " Pa | "
    << N(o.elastic.wholeYoungModulus) << " Pa | "
    << Percent(o.elastic.wholeYoungModulus, in.targets.youngModulus) << " |\n"
    << "| nu_M, whole length (eq 3.12) | " << N(in.targets.poissonRatio) << " | "
    << N(o.elastic.wholePoissonRatio) << " | "
    << N(o.elastic.wholePoissonRatio - in.targets.poissonRatio) << " (absolute) |\n"
    << "| sigma_Mf | " << N(in.targets.failureStress) << " Pa | " << N(o.strength.failureStress)
    << " Pa | " << Percent(o.strength.failureStress, in.targets.failureStress)
    << " (crack started at x/L0 = " << N(o.strength.crackStart) << ", "
    << N(o.strength.crackStartDepth) << " D from the nearer face) |\n"
    << "| rho_M = rho_mu f | " << N(in.targets.density) << " kg/m^3 | "
    << N(o.density * o.volumeFraction) << " kg/m^3 | exact by construction |\n\n"
    << Misses(o) << "Linearity of E_M in E_mu: E_M(E_mu/2) differs from E_M(E_mu)/2 by "
    << N(100. * o.linearityError) << " %. Proportionality of sigma_Mf to sigma_mu_f: "
    << (in.settings.quick ? std::string("not checked (quick)")
                          : N(100. * o.proportionalityError) + " % at 0.7 sigma_mu_f")
    << ".\n\n"
    << "## Use\n\n"
    << "`beams.xml` holds the two PreProcessing lines (ConvertBondToBeam, SetDensity); "
       "`parameters.txt` the same values as `granoo run` options, e.g.\n\n"
    << "    granoo run examples/tension/TensionStatic.inp -D sample=SAMPLE.gdd " << Parameters(o)
    << "\n## Runs\n\n"
    << "| Step | E_mu [Pa] | r~_mu | sigma_mu_f [Pa] | E_M [Pa] | nu_M | sigma_Mf [Pa] | s |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  for (const Run& r : o.runs) {
    const bool strength = r.step == "strength";
    m << "| " << r.step << " | " << N(r.micro.youngModulus) << " | " << N(r.micro.radiusRatio)
      << " | " << (strength ? N(r.micro.failureStress) : "-") << " | "
      << (strength ? "-" : N(r.elastic.youngModulus)) << " | "
      << (strength ? "-" : N(r.elastic.poissonRatio)) << " | "
      << (strength ? N(r.strength.failureStress) : "-") << " | " << N(r.seconds) << " |\n";
  }
  if (plotted)
    m << "\n## Plots\n\n![nu_M(r~_mu)](poisson.png)\n![E_M(E_mu)](young.png)\n"
      << "![sigma_Mf(sigma_mu_f)](strength.png)\n";
  else
    m << "\nNo plots: /usr/bin/python3 with matplotlib was not available.\n";
  return m.str();
}

} // namespace

std::string MissText(const Miss& m) {
  return "the " + m.step + " step missed its tolerance: " + m.quantity + " = " +
         Json::Number(m.reached) + ", wanted " + Json::Number(m.wanted) + " within " +
         (m.relative ? Json::Number(100. * m.tolerance) + " %" : Json::Number(m.tolerance));
}

void WriteReport(const std::string& out, const ReportInput& in) {
  std::error_code status;
  std::filesystem::create_directories(out, status);
  if (status)
    throw Util::Error("cannot create the output directory '" + out + "': " + status.message());
  const Outcome& o = *in.outcome;
  Util::WriteFileAtomically(out + "/runs.csv", RunsCsv(o));
  Util::WriteFileAtomically(out + "/beams.xml", BeamsXml(o));
  Util::WriteFileAtomically(out + "/parameters.txt", Parameters(o));
  Util::WriteFileAtomically(out + "/calibration.json", CalibrationJson(in));
  Util::WriteFileAtomically(out + "/plot_calibration.py", PlotScript);
  const std::string command = "/usr/bin/python3 '" + out + "/plot_calibration.py' '" + out + "'";
  const bool plotted = std::system(command.c_str()) == 0;
  if (!plotted)
    std::cerr << "granoo-calibrate: warning: the plots were not made (" << command << " failed)\n";
  Util::WriteFileAtomically(out + "/report.md", ReportMarkdown(in, plotted));
}

} // namespace Calibrate
