// The equivalent specimen of a box sample and its whole-length E_M, nu_M, by hand.
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/TensionElasticity.hpp"
#include "GranOO/DEM/TensionSpecimen.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

namespace {

using DEM::DiscreteDomain;
using DEM::TensionSpecimen;
using Eigen::Vector3d;

// Six spheres of radius 0.1, one on each face of a box centred on (1, 0.5, -0.2):
// xMin at x = 0, xMax at x = 2, yMin/yMax at y = 0.5 -/+ 0.4, zMin/zMax at z = -0.2 -/+ 0.3;
// so L0 = 2.2, W_y = 1.0, W_z = 0.8 (eq 3.8 along each axis: centres' spread + 2 r).
// The current placement stretches x by 1 + 1e-3 about x = 0 and y, z by 1 - 2.5e-4 about the
// centre.
DiscreteDomain Box() {
  DiscreteDomain d;
  const Vector3d centre(1., 0.5, -0.2);
  const Vector3d at[6] = {{0., 0.5, -0.2}, {2., 0.5, -0.2}, {1., 0.1, -0.2},
                          {1., 0.9, -0.2}, {1., 0.5, -0.5}, {1., 0.5, 0.1}};
  const char* sets[6] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
  for (int i = 0; i < 6; ++i) d.CreateElementSet(sets[i]).Add(d.AddSphere(at[i], 0.1, 1000.));
  d.ResetReferenceState();
  for (std::uint32_t i = 0; i < 6; ++i) {
    const Vector3d p = at[i] - centre;
    const Vector3d lateral = centre + (1. - 2.5e-4) * p;
    d.Elements().position.Set(i, Vector3d(at[i].x() * (1. + 1e-3), lateral.y(), lateral.z()));
  }
  return d;
}

TEST(TensionSpecimen, BoxSectionAxisAndModuliByHand) {
  const DiscreteDomain d = Box();
  const TensionSpecimen s0 = TensionSpecimen::Compute(d, true);
  EXPECT_EQ(s0.shape, TensionSpecimen::Shape::Box);
  EXPECT_NEAR(s0.length, 2.2, 1e-14);
  EXPECT_NEAR(s0.lateral.x(), 1.0, 1e-14);
  EXPECT_NEAR(s0.lateral.y(), 0.8, 1e-14);
  EXPECT_NEAR(s0.area, 0.8, 1e-14);
  EXPECT_LT((s0.axisOrigin - Vector3d(-0.1, 0.5, -0.2)).norm(), 1e-14);
  EXPECT_NEAR(s0.Middle(), 1.0, 1e-14);
  // dL = 2e-3 (the centres' spread grows by 1e-3 of 2); the lateral sizes' spreads shrink by
  // 2.5e-4 of 0.8 and 0.6: dR = (0.8 + 0.6) 2.5e-4 / 4, R0 = (1.0 + 0.8) / 4.
  const DEM::TensionElasticity t =
      DEM::TensionElasticity::Measure(s0, TensionSpecimen::Compute(d, false), 100.);
  EXPECT_NEAR(t.youngModulus, 100. / 0.8 * (2.2 / 2e-3), 1e-6);
  EXPECT_NEAR(t.poissonRatio, (1.4 * 2.5e-4 / 4.) / 0.45 * (2.2 / 2e-3), 1e-9);
}

TEST(TensionSpecimen, ASampleWithoutFaceSetsIsRefused) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), 0.1, 1000.);
  EXPECT_THROW(TensionSpecimen::Compute(d, true), Util::Error);
}

} // namespace
