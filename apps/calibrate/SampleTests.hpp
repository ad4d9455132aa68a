#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <string>
#include <vector>

namespace Calibrate {

// The beam parameters of a run (thesis §3.2, eq 3.5); failureStress 0 = unbreakable.
struct MicroParameters {
  double youngModulus = 0.;
  double poissonRatio = 0.3;
  double radiusRatio = 0.;
  double failureStress = 0.;
};

struct ElasticResponse {
  double youngModulus = 0.; // E_M, eq 3.11
  double poissonRatio = 0.; // nu_M, eq 3.12
  int newtonIterations = 0;
};

struct StrengthResponse {
  double failureStress = 0.;    // sigma_Mf = peak N_M / (pi R0^2), eqs 3.26-3.27
  double peakStrain = 0.;       // imposed strain 2 lambda u / L0 at the peak
  std::size_t brokenAtPeak = 0; // broken beams at the peak
  std::size_t solutions = 0;    // static solutions of the run
};

// The calibration tests on one cooked cylinder along X (sets xMin, xMax, radius), each on a
// fresh copy of the sample, solved statically (DEM::StaticSolver, docs/decisions.md):
//  * Elastic: xMin clamped (positions and orientations), xMax moved by 1e-4 L0 along X (a rigid
//    plate: the other components and the orientations free), F the plate's pull; E_M and nu_M
//    from the equivalent cylinder (eqs 3.8-3.12), as ComputeElasticProperties does.
//  * Strength: the rupture tension test of thesis §3.6.2, faces xMin and xMax moved by
//    -/+ lambda u along X (only X imposed, eqs 3.24-3.25: frictionless plates; orientations free)
//    until the reaction drops to 80% of its peak (DEM::StaticFailure); N_M =
//    (|N_xMax| + |N_xMin|)/2.
class SampleTests {
public:
  explicit SampleTests(const std::string& path); // throws Util::Error (file, sets)
  ElasticResponse Elastic(const MicroParameters& micro) const;
  StrengthResponse Strength(const MicroParameters& micro) const;
  // f = sum of the element volumes / volume of the equivalent cylinder (eqs 3.8-3.9, 3.14).
  double VolumeFraction() const;
  std::size_t ElementCount() const { return sample_.ElementCount(); }
  std::size_t BondCount() const { return sample_.BondCount(); }
  double Length() const { return length_; }
  double Radius() const { return radius_; }

private:
  DEM::DiscreteDomain Prepared(const MicroParameters& micro) const;
  DEM::DiscreteDomain sample_;
  std::vector<std::uint32_t> xMin_, xMax_;
  double length_ = 0., radius_ = 0.; // L0, R0
};

} // namespace Calibrate
