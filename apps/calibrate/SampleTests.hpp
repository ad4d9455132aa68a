#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/StaticSolver.hpp"
#include "GranOO/DEM/TensionSpecimen.hpp"

#include <functional>
#include <string>
#include <vector>

namespace Calibrate {

// The beam parameters of a run (thesis §3.2, eq 3.5); failureStress 0 = unbreakable.
struct MicroParameters {
  double youngModulus = 0.;
  double poissonRatio = 0.3;
  double radiusRatio = 0.;
  double failureStress = 0.;
  double bendingSection = 0.; // where the criterion reads the bending moment (0: mid-span)
};

// The supports of the elastic test (docs/decisions.md, "Gauge section"):
//  * ClampedPlate: xMin clamped (positions and orientations), xMax moved along X through a
//    rigid plate (every element by the same displacement, free sideways and in rotation);
//  * ClampedForce: xMin clamped, equal forces along X on the xMax elements (eq 3.10), as the
//    dynamic tension test of examples/tension does; their resultant lies at the face set's
//    centroid, off the elastic axis by up to a grain: the sample bends, which eq 3.12 sees
//    and the gauge section does not (docs/decisions.md, "Calibration tension protocol");
//  * Frictionless: both faces moved along X only, free to contract (rigid motions removed by
//    pinning the xMin element nearest the axis, and the Z motion of the one farthest along Y).
enum class ElasticEnds { ClampedPlate, ClampedForce, Frictionless };

// E_M and nu_M of the gauge section (DEM::GaugeSection), which the calibration drives to the
// targets, and of the whole length (eqs 3.11-3.12), reported beside them.
struct ElasticResponse {
  double youngModulus = 0.;      // E_M = F / (S0 eps_a), S0 = pi R0^2 (eq 3.9)
  double poissonRatio = 0.;      // nu_M = -eps_r / eps_a
  double wholeYoungModulus = 0.; // eq 3.11
  double wholePoissonRatio = 0.; // eq 3.12
  int newtonIterations = 0;
};

struct StrengthResponse {
  double failureStress = 0.;    // sigma_Mf = peak N_M / (pi R0^2), eqs 3.26-3.27
  double peakStrain = 0.;       // imposed strain 2 lambda u / L0 at the peak
  std::size_t brokenAtPeak = 0; // broken beams at the peak
  std::size_t solutions = 0;    // static solutions of the run
  // Where the crack started: the first broken beam's mid-point, as its abscissa over L0 from
  // the xMin end (0 to 1) and its distance to the nearer face in diameters 2 R0.
  double crackStart = 0., crackStartDepth = 0.;
};

// The calibration tests on one cooked cylinder (sets xMin, xMax, radius) or box (xMin ... zMax)
// along X, each on a
// fresh copy of the sample, solved statically (DEM::StaticSolver, docs/decisions.md):
//  * Elastic: a strain of about 1e-4 along X with the supports `ends`, F the pull on xMax; E_M
//    and nu_M of the gauge section and of the whole length (eqs 3.8-3.12), as
//    ComputeElasticProperties measures them.
//  * Strength: the rupture tension test of thesis §3.6.2, faces xMin and xMax moved by
//    -/+ lambda u along X (only X imposed, eqs 3.24-3.25: frictionless plates; orientations free)
//    until the reaction drops to 80% of its peak (DEM::StaticFailure); N_M =
//    (|N_xMax| + |N_xMin|)/2.
class SampleTests {
public:
  // Throws Util::Error (file, sets, a sample too short for the gauge section).
  SampleTests(const std::string& path, ElasticEnds ends);
  ElasticResponse Elastic(const MicroParameters& micro) const;
  StrengthResponse Strength(const MicroParameters& micro) const;
  // f = sum of the element volumes / volume of the equivalent cylinder (eqs 3.8-3.9, 3.14).
  double VolumeFraction() const;
  std::size_t ElementCount() const { return sample_.ElementCount(); }
  std::size_t BondCount() const { return sample_.BondCount(); }
  const DEM::TensionSpecimen& Specimen() const { return specimen_; }
  ElasticEnds Ends() const { return ends_; }

private:
  // A copy of the sample with beams of `micro`, those of the grips unbreakable when gripped.
  DEM::DiscreteDomain Prepared(const MicroParameters& micro, bool gripped) const;
  // Supports and load of the elastic test; returns the pull F on xMax once solved.
  std::function<double()> Supports(DEM::StaticSolver& solver, const DEM::DiscreteDomain& d,
                                   double beamModulus) const;
  DEM::DiscreteDomain sample_;
  ElasticEnds ends_;
  std::vector<std::uint32_t> xMin_, xMax_;
  DEM::TensionSpecimen specimen_; // of the reference positions: L0, S0
};

} // namespace Calibrate
