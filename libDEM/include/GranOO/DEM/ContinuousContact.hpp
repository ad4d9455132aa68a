#pragma once

#include "GranOO/DEM/ContactLaw.hpp"

namespace DEM {

// The contact law "Continuous" (thesis eqs 4.1-4.4): the linear contact between two elements of
// a continuous material of (macroscopic) Young's modulus E. Each element is a block of length
// R_n and section 2R_n x 2R_n, K_n = 4 E_n R_n (eq 4.2), and the two blocks are in series,
// K = K1 K2 / (K1 + K2) (eq 4.3; one material: K = 4 E R1 R2 / (R1 + R2), eq 4.4); a plane is
// rigid: K = K_n of the sphere. E is the law's YoungModulus or, when it is 0, each element's
// material modulus. F = K delta.
class ContinuousContact final : public ContactLawBase<ContinuousContact> {
public:
  void CheckParameters(const std::vector<double>& parameters) const override;
  void Configure(const std::vector<double>& parameters) override { modulus_ = parameters[0]; }
  bool UsesMaterials() const override { return modulus_ == 0.; }
  double PairConstant(const ElementArrays& elements, std::uint32_t i,
                      std::uint32_t j) const override {
    const auto block = [&](std::uint32_t n) { // eq 4.2
      return 4. * (modulus_ > 0. ? modulus_ : elements.MaterialOf(n).youngModulus) *
             elements.radius[n];
    };
    if (elements.IsPlane(i)) return block(j);
    if (elements.IsPlane(j)) return block(i);
    const double k1 = block(i), k2 = block(j);
    return k1 * k2 / (k1 + k2); // eq 4.3
  }
  static double ForceOf(double k, double overlap) { return k * overlap; } // eq 4.1
  static double StiffnessOf(double k, double) { return k; }
  static double SecantOf(double k, double) { return k; }

private:
  double modulus_ = 0.;
};

} // namespace DEM
