#pragma once

#include "GranOO/DEM/BondLaw.hpp"

namespace DEM {

// A linear axial spring along the chord, registered as the bond law "Spring": force
// k (L - L0) (thesis eq 3.1 with the normal stiffness only), no torque, never breaks.
class SpringLaw final : public BondLawBase<SpringLaw> {
public:
  enum ColumnId { Stiffness };

  SpringLaw();

  void CheckParameters(const std::vector<double>& parameters) const override;
  void Assign(const ElementArrays& elements, BondArrays& bonds, std::uint32_t bond,
              const std::vector<double>& parameters) override;
  void Compute(const BondPass& pass, long begin, long end, BondEnergy& energy) override;
  BondResponse Evaluate(const BondArrays& bonds, std::uint32_t bond, const Eigen::Vector3d& p1,
                        const Eigen::Quaterniond& q1, const Eigen::Vector3d& p2,
                        const Eigen::Quaterniond& q2) const override;
  BondStiffness StableStiffness(const BondArrays& bonds, std::uint32_t bond) const override {
    (void)bonds;
    return {Column(Stiffness)[bond], 0.};
  }
};

} // namespace DEM
