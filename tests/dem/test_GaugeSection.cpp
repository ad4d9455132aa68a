// The gauge-section strains against hand-made displacement fields on a lattice cylinder: a
// uniform strain is read exactly, whatever rigid motion, twist or bending is superposed.
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/GaugeSection.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using DEM::DiscreteDomain;
using DEM::TensionSpecimen;
using DEM::GaugeSection;
using Eigen::Vector3d;

constexpr double R = 1e-4, Spacing = 2. * R;
constexpr int Along = 40, Across = 11; // a cylinder of length 4 diameters

// Spheres on a cubic lattice inside a cylinder along X, symmetric about its axis (y = z = 0),
// or with a quarter of the sites left empty in an irregular pattern; the reference state is
// the lattice, the current one the lattice moved by u(x0).
DiscreteDomain Lattice(const std::function<Vector3d(const Vector3d&)>& u, bool irregular = false) {
  DiscreteDomain d;
  const double centre = 0.5 * (Across - 1);
  for (int i = 0; i < Along; ++i)
    for (int j = 0; j < Across; ++j)
      for (int k = 0; k < Across; ++k)
        if (std::hypot(j - centre, k - centre) <= 0.5 * Across &&
            !(irregular && (7 * i + 3 * j * j + 5 * k) % 4 == 0))
          d.AddSphere(Vector3d(Spacing * i, Spacing * (j - centre), Spacing * (k - centre)), R,
                      2500.);
  d.ResetReferenceState();
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    d.Elements().position.Set(i, d.Elements().initialPosition.Get(i) +
                                     u(d.Elements().initialPosition.Get(i)));
  return d;
}

TensionSpecimen Cylinder() {
  TensionSpecimen c;
  c.length = Spacing * Along;
  c.axisOrigin = Vector3d(-R, 0., 0.);
  c.lateral = Eigen::Vector2d::Constant(Spacing * Across);
  c.area = M_PI * 0.25 * c.lateral.prod();
  return c;
}

constexpr double Strain = 1e-4, Poisson = 0.2;

Vector3d Uniaxial(const Vector3d& p) {
  return Vector3d(Strain * p.x(), -Poisson * Strain * p.y(), -Poisson * Strain * p.z());
}

TEST(GaugeSection, ReadsAUniformStrainExactly) {
  const GaugeSection g = GaugeSection::Measure(Lattice(Uniaxial), Cylinder());
  EXPECT_NEAR(g.axialStrain, Strain, 1e-12 * Strain);
  EXPECT_NEAR(g.lateralStrain, -Poisson * Strain, 1e-12 * Strain);
  EXPECT_NEAR(g.PoissonRatio(), Poisson, 1e-10);
  // Slabs at -/+ L0/4 of the middle, 2 diameters thick: lattice planes 9-10 and 29-30.
  EXPECT_NEAR(g.gaugeLength, 20. * Spacing, 1e-12 * Spacing);
  // E = F / (S0 eps_a) by hand.
  const double expected = 2. / (M_PI * 1e-6) / Strain;
  EXPECT_NEAR(g.YoungModulus(2., M_PI * 1e-6), expected, 1e-10 * expected);
}

TEST(GaugeSection, IgnoresRigidMotionTwistAndBending) {
  const double xc = Cylinder().Middle();
  const double curvature = 3., twist = 2e-3, angle = 1e-7;
  const auto field = [&](const Vector3d& p) {
    const double s = p.x() - xc;
    Vector3d u = Uniaxial(p) + Vector3d(3e-6, -2e-6, 5e-7);      // a translation
    u += angle * Vector3d(0., 0., 1.).cross(p);                    // a small rotation about z
    u += twist * s * Vector3d(1., 0., 0.).cross(p);                // a twist about X
    u += Vector3d(-curvature * s * p.y(), 0.5 * curvature * s * s, 0.) * 1e-6; // a bending
    return u;
  };
  const GaugeSection g = GaugeSection::Measure(Lattice(field), Cylinder());
  EXPECT_NEAR(g.axialStrain, Strain, 1e-11 * Strain);
  EXPECT_NEAR(g.lateralStrain, -Poisson * Strain, 1e-11 * Strain);
}

TEST(GaugeSection, ReadsAUniformStrainOnAnIrregularSampleWhateverItsTranslation) {
  // The slices' centroids are off the axis: only the subtraction of each slice's mean
  // displacement keeps the translation out of the lateral strain.
  const auto field = [](const Vector3d& p) -> Vector3d {
    return Uniaxial(p) + Vector3d(3e-6, -2e-6, 5e-6);
  };
  const GaugeSection g = GaugeSection::Measure(Lattice(field, true), Cylinder());
  EXPECT_NEAR(g.axialStrain, Strain, 1e-11 * Strain);
  EXPECT_NEAR(g.lateralStrain, -Poisson * Strain, 1e-11 * Strain);
}

TEST(GaugeSection, RefusesASampleTooShortForItsSlabs) {
  GaugeSection::Options o;
  o.slabThickness = 1e-3; // thinner than the lattice's spacing: slabs hold no element
  EXPECT_THROW(GaugeSection::Measure(Lattice(Uniaxial), Cylinder(), o), Util::Error);
}

} // namespace
