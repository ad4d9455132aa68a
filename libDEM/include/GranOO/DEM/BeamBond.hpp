#pragma once

#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/Bond.hpp"

namespace DEM {

// Handle over a bond carrying the Euler-Bernoulli beam law (BeamLaw).
class BeamBond : public Bond {
public:
  BeamBond(DiscreteDomain& domain, std::uint32_t index); // contract: the bond is a Beam

  double GetYoungModulus() const { return Get(BeamLaw::YoungModulus); }
  double GetPoissonRatio() const { return Get(BeamLaw::PoissonRatio); }
  double GetRadius() const { return Get(BeamLaw::Radius); }
  double GetFailureStress() const { return Get(BeamLaw::FailureStress); }
  // sigma_I / sigma_f of the last update (>= 1 means the bond broke).
  double GetStressRatio() const { return B().stressRatio[index_]; }
  BeamStiffness GetStiffness() const { return law_->StiffnessOf(B(), index_); }
  BeamRest GetRest() const { return BeamLaw::RestOf(B(), index_); }

private:
  double Get(BeamLaw::ColumnId c) const { return law_->Column(c)[index_]; }
  const BeamLaw* law_;
};

} // namespace DEM
