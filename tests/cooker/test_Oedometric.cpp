// A periodic bonded block under uniaxial strain (docs/model.md, "Periodic domains"). Cooked
// with `cooker box --periodic xz` (walls on y), given the calibrated silica beams of
// examples/micro-parameters.json and solved statically, in two states:
//   A: the plates on yMin and yMax pulled apart (a strain of 1e-4), the periods fixed: the
//      uniaxial strain of an oedometer, no lateral strain;
//   B: the plates held, both periods stretched by 1e-4 (the lateral strain of the cell).
// In a gauge section away from the plates (the middle half), the strains are measured by an
// extensometer (two slabs at +-L/4) and the stresses by the bonds' virial. A's stress over its
// strain is the oedometric modulus M. The two states together give the block's own uniaxial-
// stress response along y (the lateral stresses cancelled by superposition): E_M and nu_M. For
// an isotropic elastic material M = E (1 - nu) / ((1 + nu) (1 - 2 nu)) within 3 %, and the
// stiffness is symmetric: the lateral stress of A per axial strain equals the axial stress of
// B per lateral strain (halved: two lateral axes).
#include "CompactionCooker.hpp"

#include "GranOO/DEM/StaticSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

constexpr double E = 232.2547e9, Nu = 0.3, RadiusRatio = 0.707667; // micro parameters
constexpr double Side = 0.01, Height = 0.02; // m: x and z periods, y length
constexpr double Strain = 1e-4;

struct Gauge {
  double axialStrain = 0.;          // yy, extensometer
  double axialStress = 0., lateralStress = 0.; // yy and (xx + zz) / 2, virial
};

DEM::DiscreteDomain CookBlock() {
  CookOptions o;
  o.shape = Container::Kind::Box;
  o.size = Eigen::Vector3d(Side, Height, Side);
  o.count = 4000;
  o.method = CookOptions::Method::Growth;
  o.surface = CookOptions::Surface::Walls;
  o.periodic = {true, false, true};
  o.seed = 3;
  DEM::DiscreteDomain d = CompactionCooker::Cook(o).domain;
  for (std::uint32_t b = 0; b < d.BondCount(); ++b) d.MakeBeam(b, E, Nu, RadiusRatio, 0.);
  return d;
}

// Solves the block with the plates moved apart by `axial` x Height and the periods stretched
// by `lateral`, then measures the gauge section.
Gauge Solve(DEM::DiscreteDomain d, double axial, double lateral) {
  DEM::ElementArrays& e = d.Elements();
  DEM::PeriodicBox box = d.Periodicity();
  for (int a : {0, 2}) box.length[a] *= 1. + lateral;
  d.SetPeriodicity(box);
  for (std::uint32_t i = 0; i < e.Size(); ++i) // the affine placement: Newton's first guess
    for (int a : {0, 2})
      e.position.Component(a)[i] = box.lower[a] + (e.position.Get(i)[a] - box.lower[a]) *
                                                      (1. + lateral);
  double yc = 0., diameter = 0.;
  for (std::uint32_t i = 0; i < e.Size(); ++i) {
    yc += e.initialPosition.y[i] / e.Size();
    diameter += 2. * e.radius[i] / e.Size();
  }
  DEM::StaticSolver solver(d);
  const double u = 0.5 * axial * Height;
  for (std::uint32_t i : d.GetElementSet("yMin"))
    solver.Prescribe(i, e.position.Get(i) - Eigen::Vector3d(0., u, 0.), 2);
  for (std::uint32_t i : d.GetElementSet("yMax"))
    solver.Prescribe(i, e.position.Get(i) + Eigen::Vector3d(0., u, 0.), 2);
  const DEM::StaticSolver::Result r = solver.Solve({});
  EXPECT_TRUE(r.converged) << r.residual;

  Gauge g;
  double slab[2][3] = {{0., 0., 0.}, {0., 0., 0.}}; // sum y0, sum uy, count
  for (std::uint32_t i = 0; i < e.Size(); ++i) {
    const double y0 = e.initialPosition.y[i];
    for (int s = 0; s < 2; ++s)
      if (std::abs(y0 - (yc + (s ? 0.25 : -0.25) * Height)) < diameter)
        slab[s][0] += y0, slab[s][1] += e.position.y[i] - y0, slab[s][2] += 1.;
  }
  g.axialStrain = (slab[1][1] / slab[1][2] - slab[0][1] / slab[0][2]) /
                  (slab[1][0] / slab[1][2] - slab[0][0] / slab[0][2]);
  // Virial of the bonds whose mid-point lies in the middle half: sigma = sum d (x) f1 / V, d
  // from element 1 to element 2, f1 the bond's force on element 1 (tension positive).
  const DEM::BondArrays& b = d.Bonds();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < b.Size(); ++k) {
    const std::uint32_t i = b.first[k], j = b.second[k];
    const Eigen::Vector3d sep = e.Separation(i, j);
    if (std::abs(e.position.y[i] + 0.5 * sep.y() - yc) > 0.25 * Height) continue;
    sum += sep.cwiseProduct(b.force1.Get(k));
  }
  sum /= box.length.x() * box.length.z() * 0.5 * Height;
  g.axialStress = sum.y();
  g.lateralStress = 0.5 * (sum.x() + sum.z());
  return g;
}

TEST(Oedometric, PeriodicBlockUnderUniaxialStrainGivesTheOedometricModulus) {
  const DEM::DiscreteDomain block = CookBlock();
  const Gauge a = Solve(block, Strain, 0.), b = Solve(block, 0., Strain);
  // sigma_yy = C11 eps_yy + 2 C12 eps_l and sigma_l = C12 eps_yy + C22 eps_l, with
  // C22 = C_xxxx + C_xxzz (transversely isotropic about y, the cooking axis).
  const double c11 = a.axialStress / a.axialStrain;
  const double c12 = a.lateralStress / a.axialStrain;
  const double c22 = (b.lateralStress - c12 * b.axialStrain) / Strain;
  const double c12FromB = (b.axialStress - c11 * b.axialStrain) / (2. * Strain);
  const double poissonRatio = c12 / c22;
  const double youngModulus = c11 - 2. * c12 * c12 / c22;
  const double expected =
      youngModulus * (1. - poissonRatio) / ((1. + poissonRatio) * (1. - 2. * poissonRatio));
  std::printf("[ oedometer ] 4000-element block: M = %.2f GPa (A: strain %.4e); own E_M %.2f "
              "GPa, nu_M %.4f -> E(1-nu)/((1+nu)(1-2nu)) = %.2f GPa (%+.2f %%); C12 %.2f GPa "
              "(A) / %.2f GPa (B)\n",
              c11 / 1e9, a.axialStrain, youngModulus / 1e9, poissonRatio, expected / 1e9,
              100. * (c11 / expected - 1.), c12 / 1e9, c12FromB / 1e9);
  EXPECT_NEAR(c11 / expected, 1., 0.03);
  EXPECT_NEAR(c12FromB / c12, 1., 0.03); // a symmetric stiffness (Maxwell-Betti)
  EXPECT_GT(poissonRatio, 0.1);          // a silica-like packing, not a degenerate one
  EXPECT_LT(poissonRatio, 0.3);
}

} // namespace
