#pragma once

#include "GranOO/DEM/ContactLaw.hpp"

namespace DEM {

// The contact law "Continuous" (thesis eqs 4.1-4.4): the linear contact between two elements of
// a continuous material of (macroscopic) Young's modulus E. Each element is a block of length
// R_n and section 2R_n x 2R_n, K_n = 4 E R_n, and the two blocks are in series:
// K = 4 E R1 R2 / (R1 + R2); F = K delta.
class ContinuousContact final : public ContactLawBase<ContinuousContact> {
public:
  void CheckParameters(const std::vector<double>& parameters) const override;
  void Configure(const std::vector<double>& parameters) override { modulus_ = parameters[0]; }
  double PairConstant(const ElementArrays& elements, std::uint32_t i,
                      std::uint32_t j) const override {
    const double r1 = elements.radius[i], r2 = elements.radius[j];
    return 4. * modulus_ * r1 * r2 / (r1 + r2); // eq 4.4
  }
  static double ForceOf(double k, double overlap) { return k * overlap; } // eq 4.1
  static double StiffnessOf(double k, double) { return k; }

private:
  double modulus_ = 0.;
};

} // namespace DEM
