#pragma once

#include "GranOO/DEM/ContactLaw.hpp"

#include <cmath>

namespace DEM {

// The contact law "Hertz", sphere/sphere and plane/sphere (thesis eqs 4.5-4.7 with the
// standard effective modulus): F = (4/3) E* sqrt(R*) delta^1.5. E* comes from the law's
// YoungModulus and PoissonRatio (one material for every element) or, when YoungModulus is 0,
// from the materials of the two elements.
class HertzContact final : public ContactLawBase<HertzContact> {
public:
  void CheckParameters(const std::vector<double>& parameters) const override;
  void Configure(const std::vector<double>& parameters) override;
  bool UsesMaterials() const override { return fromMaterials_; }
  double PairConstant(const ElementArrays& elements, std::uint32_t i,
                      std::uint32_t j) const override {
    const double modulus = fromMaterials_ ? PairModulus(elements, i, j) : effectiveModulus_;
    return HertzConstant(modulus, PairRadius(elements, i, j));
  }
  static double ForceOf(double constant, double overlap) {
    return constant * overlap * std::sqrt(overlap);
  }
  static double SecantOf(double constant, double overlap) { return constant * std::sqrt(overlap); }
  // dF/d(delta) = 3/2 constant sqrt(delta).
  static double StiffnessOf(double constant, double overlap) {
    return 1.5 * constant * std::sqrt(overlap);
  }

private:
  double effectiveModulus_ = 0.;
  bool fromMaterials_ = false;
};

} // namespace DEM
