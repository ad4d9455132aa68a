#pragma once

#include "SampleTests.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace Cluster {
class Ranks;
}

namespace Calibrate {

// Target macroscopic properties (thesis Table 1.3 for silica).
struct Targets {
  double youngModulus = 0., poissonRatio = 0., density = 0., failureStress = 0.;
};

struct Settings {
  int threads = 1; // per rank
  int ranks = 1;   // of an mpirun launch (reported; Cluster::Ranks shares the runs)
  bool quick = false;
  double microPoissonRatio = 0.3; // fixed, thesis §3.4.2 (it barely matters: Table 3.1)
  double bendingSection = 0.;     // the beams' BendingSection (0: mid-span, thesis eq 3.23)
  // Generic search bounds of the dimensionless radius (thesis eq 3.5).
  double radiusRatioMin = 0.3, radiusRatioMax = 1.0; // the thesis's parametric study
  int refinements = 8; // runs of the nu_M refinement after the sweep at most
};

// A step that ended outside its tolerance: what it reached, what was wanted, what to try.
struct Miss {
  std::string step;     // "poisson", "young", "strength"
  std::string quantity; // "nu_M", "E_M", "sigma_Mf"
  double reached = 0., wanted = 0.;
  double tolerance = 0.; // |reached - wanted|, relative to wanted when relative
  bool relative = true;
  std::string advice;
};

// One run of the calibration, for the report.
struct Run {
  std::string step; // "poisson", "young", "strength"
  MicroParameters micro;
  ElasticResponse elastic;   // elastic runs
  StrengthResponse strength; // strength runs
  double seconds = 0.;
};

struct Outcome {
  MicroParameters micro;
  double density = 0.;        // rho_mu = rho_M / f (eq 3.14)
  double volumeFraction = 0.; // f
  ElasticResponse elastic;    // E_M, nu_M with the final parameters
  StrengthResponse strength;  // sigma_Mf with the final parameters
  double linearityError = 0.;     // |E_M(E_mu/2) * 2 / E_M(E_mu) - 1|
  double proportionalityError = NAN; // same for sigma_Mf(sigma_mu_f); NaN if not checked
  std::vector<Run> runs;
  std::vector<Miss> misses; // empty when every step met its tolerance
  double seconds = 0.;
};

// The thesis's three-step calibration (thesis §3.4.2–3.4.3, §3.5, §3.6.3), with static tests:
//  1. nu_M depends on r~_mu only (Table 3.2): a sweep of r~_mu over generic bounds, run in
//     parallel, brackets the target; inverse interpolation through the nearest points then
//     refines it (|nu_M - target| < 1e-4, 5e-4 with quick; at most `refinements` runs), each
//     refinement run at the E_mu expected to give E_target, so at the final strain.
//  2. E_M is linear in E_mu: E_mu = E_target E_mu,trial / E_M(trial), checked by a run at E_mu
//     and one at E_mu / 2; secant corrections (two at most) while E_M misses by over 0.02 %.
//  3. rho_mu = rho_M / f (eq 3.14).
//  4. sigma_Mf is proportional to sigma_mu_f for a fixed sample and elastic parameters (the
//     stress field scales with the load, and so does every break): one trial, scaling, then a
//     check at the result (and at 0.7 of it unless quick); secant corrections (two at most,
//     one with quick) while the check misses by over 0.2 % (1 % with quick).
// A step still outside its tolerance after its runs is recorded in Outcome::misses, and the
// calibration goes on, so that its report shows every step.
// The runs of a step that do not depend on each other run in parallel on `threads` threads
// (each run single-threaded); results do not depend on the thread count.
class Calibration {
public:
  // The runs of each step are shared among `ranks` (one rank: this process alone).
  Calibration(const SampleTests& tests, Targets targets, Settings settings,
              const Cluster::Ranks& ranks, std::function<void(const std::string&)> progress);
  Outcome Execute();

private:
  std::vector<ElasticResponse> ElasticRuns(const std::string& step,
                                           const std::vector<MicroParameters>& micro);
  std::vector<StrengthResponse> StrengthRuns(const std::vector<MicroParameters>& micro);
  Run CalibrateRadiusRatio();
  void CalibrateYoungModulus(double radiusRatio, double trialYoungModulus);
  void CalibrateStrength();
  MicroParameters Elastic(double radiusRatio, double youngModulus) const;

  const SampleTests& tests_;
  Targets targets_;
  Settings settings_;
  const Cluster::Ranks& ranks_;
  std::function<void(const std::string&)> progress_;
  Outcome outcome_;
};

} // namespace Calibrate
