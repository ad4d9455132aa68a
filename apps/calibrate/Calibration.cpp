#include "Calibration.hpp"

#include "GranOO/Cluster/Ranks.hpp"
#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <sstream>
#include <type_traits>

namespace Calibrate {

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The bytes of a trivially copyable value, and back.
template <class T> std::string Bytes(const T& value) {
  return std::string(reinterpret_cast<const char*>(&value), sizeof value);
}
template <class T> T FromBytes(const std::string& bytes) {
  T value;
  std::memcpy(&value, bytes.data(), sizeof value);
  return value;
}

// out[i] = run(i) for i < n: item i on rank i mod N of an mpirun launch (Cluster::Ranks), each
// rank's items on `threads` threads (dynamic schedule: runs differ in cost), then every result
// on every rank, so that each rank takes the calibration's next step alike. The first error is
// rethrown (a rank's own as it was, another rank's as its text). Each run is independent, so
// the results depend neither on threads nor on ranks.
template <class Result, class Function>
std::vector<Result> ParallelMap(const Cluster::Ranks& ranks, std::size_t n, int threads,
                                std::vector<double>& seconds, const Function& run) {
  static_assert(std::is_trivially_copyable_v<Result>, "results travel between ranks as bytes");
  std::vector<Result> out(n);
  std::vector<std::exception_ptr> errors(n);
  std::vector<std::string> errorTexts(n);
  seconds.assign(n, 0.);
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < n; ++i)
    if (ranks.Mine(i)) mine.push_back(i);
  const long count = static_cast<long>(mine.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long k = 0; k < count; ++k) {
    const std::size_t i = mine[static_cast<std::size_t>(k)];
    const auto start = std::chrono::steady_clock::now();
    try {
      out[i] = run(i);
    } catch (const std::exception& e) {
      errors[i] = std::current_exception(), errorTexts[i] = e.what();
    } catch (...) {
      errors[i] = std::current_exception(), errorTexts[i] = "unknown error";
    }
    seconds[i] = Seconds(start);
  }
  std::vector<std::string> fields; // per item: index, result, seconds, error
  for (const std::size_t i : mine)
    fields.insert(fields.end(), {std::to_string(i), Bytes(out[i]), Bytes(seconds[i]),
                                 errorTexts[i]});
  for (const std::string& from : ranks.Exchange(Cluster::Ranks::Pack(fields))) {
    const std::vector<std::string> f = Cluster::Ranks::Unpack(from);
    for (std::size_t k = 0; k + 3 < f.size(); k += 4) {
      const std::size_t i = std::stoull(f[k]);
      out[i] = FromBytes<Result>(f[k + 1]), seconds[i] = FromBytes<double>(f[k + 2]);
      errorTexts[i] = f[k + 3];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    if (!errorTexts[i].empty()) throw Util::Error(errorTexts[i]);
  }
  return out;
}

std::string Text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// r at which nu(r) = target by Lagrange interpolation of r(nu) through the (up to) three
// points nearest the target, kept inside the bracket [lo, hi] (linear interpolation there
// otherwise).
double InverseInterpolation(const std::vector<std::pair<double, double>>& points, double target,
                            std::pair<double, double> lo, std::pair<double, double> hi) {
  std::vector<std::pair<double, double>> near = points;
  std::sort(near.begin(), near.end(), [&](const auto& a, const auto& b) {
    return std::abs(a.second - target) < std::abs(b.second - target);
  });
  near.resize(std::min<std::size_t>(3, near.size()));
  double r = 0.;
  bool distinct = true;
  for (std::size_t i = 0; i < near.size(); ++i) {
    double term = near[i].first;
    for (std::size_t j = 0; j < near.size(); ++j) {
      if (j == i) continue;
      const double gap = near[i].second - near[j].second;
      distinct = distinct && gap != 0.;
      term *= (target - near[j].second) / gap;
    }
    r += term;
  }
  const double a = std::min(lo.first, hi.first), b = std::max(lo.first, hi.first);
  if (distinct && near.size() == 3 && r > a && r < b) return r;
  return lo.first + (target - lo.second) * (hi.first - lo.first) / (hi.second - lo.second);
}

} // namespace

Calibration::Calibration(const SampleTests& tests, Targets targets, Settings settings,
                         const Cluster::Ranks& ranks,
                         std::function<void(const std::string&)> progress)
    : tests_(tests), targets_(targets), settings_(settings), ranks_(ranks),
      progress_(std::move(progress)) {}

MicroParameters Calibration::Elastic(double radiusRatio, double youngModulus) const {
  MicroParameters m;
  m.youngModulus = youngModulus;
  m.poissonRatio = settings_.microPoissonRatio;
  m.radiusRatio = radiusRatio;
  m.bendingSection = settings_.bendingSection;
  return m;
}

std::vector<ElasticResponse> Calibration::ElasticRuns(const std::string& step,
                                                      const std::vector<MicroParameters>& micro) {
  std::vector<double> seconds;
  const std::vector<ElasticResponse> out = ParallelMap<ElasticResponse>(
      ranks_, micro.size(), settings_.threads, seconds,
      [&](std::size_t i) { return tests_.Elastic(micro[i]); });
  for (std::size_t i = 0; i < micro.size(); ++i) {
    Run run;
    run.step = step;
    run.micro = micro[i];
    run.elastic = out[i];
    run.seconds = seconds[i];
    outcome_.runs.push_back(run);
    progress_(step + ": E_mu = " + Text(micro[i].youngModulus) + " Pa, r~_mu = " +
              Text(micro[i].radiusRatio) + " -> E_M = " + Text(out[i].youngModulus) +
              " Pa, nu_M = " + Text(out[i].poissonRatio) + " (" + Text(seconds[i]) + " s)");
  }
  return out;
}

std::vector<StrengthResponse> Calibration::StrengthRuns(const std::vector<MicroParameters>& micro) {
  std::vector<double> seconds;
  const std::vector<StrengthResponse> out = ParallelMap<StrengthResponse>(
      ranks_, micro.size(), settings_.threads, seconds,
      [&](std::size_t i) { return tests_.Strength(micro[i]); });
  for (std::size_t i = 0; i < micro.size(); ++i) {
    Run run;
    run.step = "strength";
    run.micro = micro[i];
    run.strength = out[i];
    run.seconds = seconds[i];
    outcome_.runs.push_back(run);
    progress_("strength: sigma_mu_f = " + Text(micro[i].failureStress) + " Pa -> sigma_Mf = " +
              Text(out[i].failureStress) + " Pa (" + std::to_string(out[i].brokenAtPeak) +
              " broken at the peak, " + std::to_string(out[i].solutions) +
              " solutions, crack started at x/L0 = " + Text(out[i].crackStart) + ", " +
              Text(out[i].crackStartDepth) + " D from the nearer face, " + Text(seconds[i]) +
              " s)");
  }
  return out;
}

// Step 1: nu_M(r~_mu) = target. The sweep runs at E_mu = E_target; each refinement run at
// the E_mu that gives about E_target by the log-linear interpolation of E_M / E_mu between
// the nearest runs, so that it is loaded at the same strain (1e-4) as the final runs (nu_M
// moves by about 1e-4 per 1e-4 of strain, a geometric non-linearity). Returns the run
// closest to the target.
Run Calibration::CalibrateRadiusRatio() {
  const int count = settings_.quick ? 4 : 6;
  const double tolerance = settings_.quick ? 5e-4 : 1e-4;
  const double target = targets_.poissonRatio;
  std::vector<MicroParameters> sweep;
  for (int i = 0; i < count; ++i)
    sweep.push_back(Elastic(settings_.radiusRatioMin + (settings_.radiusRatioMax -
                                                        settings_.radiusRatioMin) *
                                                           i / (count - 1),
                            targets_.youngModulus));
  const std::vector<ElasticResponse> swept = ElasticRuns("poisson", sweep);
  std::vector<Run> done; // sorted by r~
  for (int i = 0; i < count; ++i) {
    Run r;
    r.micro = sweep[i];
    r.elastic = swept[i];
    done.push_back(r);
  }
  auto error = [&](const Run& r) { return std::abs(r.elastic.poissonRatio - target); };
  auto bracket = [&]() -> std::size_t { // index i with target between runs i and i + 1
    for (std::size_t i = 0; i + 1 < done.size(); ++i)
      if ((done[i].elastic.poissonRatio - target) * (done[i + 1].elastic.poissonRatio - target) <= 0.)
        return i;
    return done.size();
  };
  std::size_t i = bracket();
  if (i == done.size()) {
    double nuMin = done[0].elastic.poissonRatio, nuMax = nuMin;
    for (const Run& r : done)
      nuMin = std::min(nuMin, r.elastic.poissonRatio), nuMax = std::max(nuMax, r.elastic.poissonRatio);
    throw Util::Error("the target Poisson's ratio " + Text(target) + " is outside the range [" +
                          Text(nuMin) + ", " + Text(nuMax) + "] that r~_mu in [" +
                          Text(settings_.radiusRatioMin) + ", " + Text(settings_.radiusRatioMax) +
                          "] gives on this sample",
                      {}, "a beam lattice gives nu_M between about 0 and 0.35 (thesis §3.4.3); "
                          "widen --radius-range");
  }
  Run best = error(done[i]) < error(done[i + 1]) ? done[i] : done[i + 1];
  for (int iteration = 0; iteration < settings_.refinements && error(best) > tolerance;
       ++iteration) {
    std::vector<std::pair<double, double>> points; // (r~, nu_M)
    for (const Run& r : done) points.emplace_back(r.micro.radiusRatio, r.elastic.poissonRatio);
    const Run& lo = done[i];
    const Run& hi = done[i + 1];
    const double r = InverseInterpolation(points, target, points[i], points[i + 1]);
    const double w = (r - lo.micro.radiusRatio) / (hi.micro.radiusRatio - lo.micro.radiusRatio);
    const double stiffness = std::exp(
        (1. - w) * std::log(lo.elastic.youngModulus / lo.micro.youngModulus) +
        w * std::log(hi.elastic.youngModulus / hi.micro.youngModulus)); // E_M / E_mu at r
    Run run;
    run.micro = Elastic(r, targets_.youngModulus / stiffness);
    run.elastic = ElasticRuns("poisson", {run.micro})[0];
    if (error(run) < error(best)) best = run;
    done.insert(std::upper_bound(done.begin(), done.end(), run,
                                 [](const Run& a, const Run& b) {
                                   return a.micro.radiusRatio < b.micro.radiusRatio;
                                 }),
                run);
    i = bracket();
  }
  if (error(best) > tolerance)
    outcome_.misses.push_back(
        {"poisson", "nu_M", best.elastic.poissonRatio, target, tolerance, false,
         "nu_M(r~_mu) is too rough on this sample for the interpolation: allow more runs "
         "(--refinements), narrow --radius-range about r~_mu = " +
             Text(best.micro.radiusRatio) + ", or cook a larger sample"});
  return best;
}

// Step 2: E_M linear in E_mu; the trial is E_mu of the best run of step 1.
void Calibration::CalibrateYoungModulus(double radiusRatio, double trialYoungModulus) {
  const double tolerance = 2e-4;
  double youngModulus = trialYoungModulus;
  std::vector<ElasticResponse> young = ElasticRuns(
      "young", {Elastic(radiusRatio, youngModulus), Elastic(radiusRatio, 0.5 * youngModulus)});
  outcome_.linearityError = std::abs(2. * young[1].youngModulus / young[0].youngModulus - 1.);
  auto error = [&]() { return std::abs(young[0].youngModulus / targets_.youngModulus - 1.); };
  for (int k = 0; k < 2 && error() > tolerance; ++k) {
    youngModulus *= targets_.youngModulus / young[0].youngModulus; // secant correction
    young[0] = ElasticRuns("young", {Elastic(radiusRatio, youngModulus)})[0];
  }
  if (error() > tolerance)
    outcome_.misses.push_back(
        {"young", "E_M", young[0].youngModulus, targets_.youngModulus, tolerance, true,
         "E_M is not linear in E_mu on this sample (linearity error " +
             Text(100. * outcome_.linearityError) +
             " %): check the sample's static solution with --measure"});
  outcome_.micro = Elastic(radiusRatio, youngModulus);
  outcome_.elastic = young[0];
}

// Step 4: sigma_Mf proportional to sigma_mu_f. Trial at the stress scaled like the moduli.
void Calibration::CalibrateStrength() {
  const double tolerance = settings_.quick ? 1e-2 : 2e-3;
  MicroParameters trial = outcome_.micro;
  trial.failureStress =
      targets_.failureStress * outcome_.micro.youngModulus / targets_.youngModulus;
  const StrengthResponse trialStrength = StrengthRuns({trial})[0];
  MicroParameters chosen = outcome_.micro, lower = outcome_.micro;
  chosen.failureStress = targets_.failureStress * trial.failureStress / trialStrength.failureStress;
  lower.failureStress = 0.7 * chosen.failureStress;
  std::vector<StrengthResponse> checks =
      StrengthRuns(settings_.quick ? std::vector<MicroParameters>{chosen}
                                   : std::vector<MicroParameters>{chosen, lower});
  if (!settings_.quick)
    outcome_.proportionalityError =
        std::abs(checks[1].failureStress / (0.7 * checks[0].failureStress) - 1.);
  auto error = [&]() { return std::abs(checks[0].failureStress / targets_.failureStress - 1.); };
  for (int k = 0; k < (settings_.quick ? 1 : 2) && error() > tolerance; ++k) {
    chosen.failureStress *= targets_.failureStress / checks[0].failureStress; // secant
    checks[0] = StrengthRuns({chosen})[0];
  }
  if (error() > tolerance)
    outcome_.misses.push_back(
        {"strength", "sigma_Mf", checks[0].failureStress, targets_.failureStress, tolerance, true,
         "sigma_Mf is not proportional to sigma_mu_f on this sample (a few breaks decide its "
         "rupture): cook a larger sample, or keep the reached value"});
  outcome_.micro.failureStress = chosen.failureStress;
  outcome_.strength = checks[0];
}

Outcome Calibration::Execute() {
  const auto start = std::chrono::steady_clock::now();
  outcome_ = Outcome{};
  const Run poisson = CalibrateRadiusRatio(); // step 1
  CalibrateYoungModulus(poisson.micro.radiusRatio, targets_.youngModulus *
                                                       poisson.micro.youngModulus /
                                                       poisson.elastic.youngModulus);
  // Step 3: density (eq 3.14).
  outcome_.volumeFraction = tests_.VolumeFraction();
  outcome_.density = targets_.density / outcome_.volumeFraction;
  progress_("density: f = " + Text(outcome_.volumeFraction) + " -> rho_mu = " +
            Text(outcome_.density) + " kg/m^3");
  CalibrateStrength();
  outcome_.seconds = Seconds(start);
  return outcome_;
}

} // namespace Calibrate
