#pragma once

#include "GranOO/DEM/ContactLaw.hpp"

#include <cmath>

namespace DEM {

// The contact law "Hertz" between two spheres of one material (thesis eqs 4.5-4.7 with the
// standard effective modulus): F = (4/3) E* sqrt(R*) delta^1.5.
class HertzContact final : public ContactLawBase<HertzContact> {
public:
  void CheckParameters(const std::vector<double>& parameters) const override;
  void Configure(const std::vector<double>& parameters) override;
  double PairConstant(const ElementArrays& elements, std::uint32_t i,
                      std::uint32_t j) const override {
    return HertzConstant(effectiveModulus_,
                         EffectiveRadius(elements.radius[i], elements.radius[j]));
  }
  static double ForceOf(double constant, double overlap) {
    return constant * overlap * std::sqrt(overlap);
  }
  // dF/d(delta) = 3/2 constant sqrt(delta).
  static double StiffnessOf(double constant, double overlap) {
    return 1.5 * constant * std::sqrt(overlap);
  }

private:
  double effectiveModulus_ = 0.;
};

} // namespace DEM
