#pragma once

#include "GranOO/DEM/ContactLaw.hpp"

namespace DEM {

// The contact law "LinearSpring": F = k delta with one stiffness k for every pair.
class LinearSpringContact final : public ContactLawBase<LinearSpringContact> {
public:
  void CheckParameters(const std::vector<double>& parameters) const override;
  void Configure(const std::vector<double>& parameters) override { stiffness_ = parameters[0]; }
  double PairConstant(const ElementArrays&, std::uint32_t, std::uint32_t) const override {
    return stiffness_;
  }
  static double ForceOf(double k, double overlap) { return k * overlap; }
  static double StiffnessOf(double k, double) { return k; }
  static double SecantOf(double k, double) { return k; }

private:
  double stiffness_ = 0.;
};

} // namespace DEM
