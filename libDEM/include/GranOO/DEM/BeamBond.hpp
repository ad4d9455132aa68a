#pragma once

#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/Bond.hpp"

namespace DEM {

// Handle over a bond carrying the Euler-Bernoulli beam law (SPEC §4).
class BeamBond : public Bond {
public:
  BeamBond(DiscreteDomain& domain, std::uint32_t index); // contract: the bond is a Beam

  double GetYoungModulus() const { return B().youngModulus[index_]; }
  double GetPoissonRatio() const { return B().poissonRatio[index_]; }
  double GetRadius() const { return B().beamRadius[index_]; }
  double GetFailureStress() const { return B().failureStress[index_]; }
  // sigma_I / sigma_f of the last update (>= 1 means the bond broke).
  double GetStressRatio() const { return B().stressRatio[index_]; }
  BeamStiffness GetStiffness() const;
  BeamRest GetRest() const;
};

} // namespace DEM
