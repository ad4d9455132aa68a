// The PreProcessing plugins: ConvertBondToBeam, ConvertBondToSpring, SetDensity,
// ComputeOptimalTimeStep, each against a hand computation, and their input errors.

#include "test_PluginsSupport.hpp"

#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/SpringBond.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace PluginsTest;

namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Three spheres on x: radii 0.5, 0.3, 0.5 at x = 0, 1, 2; bonds 0-1 and 1-2; bond set
// "Second" = {1}; element set "Middle" = {1}.
DEM::DiscreteDomain Chain() {
  DEM::DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 0.5, 2500.);
  d.AddSphere({1., 0., 0.}, 0.3, 2500.);
  d.AddSphere({2., 0., 0.}, 0.5, 2500.);
  d.AddBond(0, 1);
  d.AddBond(1, 2);
  d.CreateBondSet("Second").Add(1);
  d.CreateElementSet("Middle").Add(1);
  return d;
}

std::string Pre(const std::string& plugin) {
  return General(0, 0.) + Phase("PreProcessing", {plugin});
}

} // namespace

TEST(PluginsRegistry, EveryStandardPlugInIsRegisteredWithItsThesisAlias) {
  const DEM::PlugInFactory& factory = DEM::PlugInFactory::Instance();
  const std::vector<std::string> names = StandardNames();
  // The plugins new in GranOO (outputs, materials, planes) have no thesis counterpart, hence
  // no "3D" alias.
  const std::vector<std::string> withoutThesisAlias{
      "ApplyCouetteDrag", "ApplyTopWall", "CreatePlane",    "DetectSurface",
      "DetectWear",       "DriveAbrasives", "MeasureSubsurfaceDamage", "SaveHDF5", "SaveOnEvent",
      "SaveVTK",          "SetMaterial",  "SetPeriodicity", "WriteBrokenBonds"};
  // The names the build found in the sources are those registered at run time (the test-only
  // plugins of this binary aside).
  std::vector<std::string> registered;
  for (const auto* entry : factory.Entries())
    if (entry->name.rfind("Test", 0) != 0) registered.push_back(entry->name);
  EXPECT_EQ(names, registered);
  for (const std::string& name : names) {
    ASSERT_TRUE(factory.Has(name)) << name;
    if (std::find(withoutThesisAlias.begin(), withoutThesisAlias.end(), name) ==
        withoutThesisAlias.end()) {
      EXPECT_EQ(factory.Get(name + "3D").name, name) << name << "3D is not an alias";
    }
    EXPECT_FALSE(factory.Get(name).doc.empty()) << name;
  }
}

TEST(PluginsConvertBondToBeam, BeamRadiusIsRadiusRatioTimesMeanElementRadius) {
  Case run(Chain(), Pre("<PlugIn Id=\"ConvertBondToBeam3D\" YoungModulus=\"1e9\" "
                        "RadiusRatio=\"0.6\" PoissonRatio=\"0.25\" FailureStress=\"3e7\"/>"));
  DEM::DiscreteDomain& d = run.Run().Domain();
  const DEM::BondArrays& b = d.Bonds();
  const DEM::BeamLaw& beam = *d.FindBondLaw<DEM::BeamLaw>();
  // Thesis eq 3.5: r_mu = 0.6 (0.5 + 0.3)/2 = 0.24 for both bonds.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(b.LawName(i), "Beam");
    EXPECT_NEAR(beam.Column(DEM::BeamLaw::Radius)[i], 0.24, 1e-15);
    EXPECT_EQ(beam.Column(DEM::BeamLaw::YoungModulus)[i], 1e9);
    EXPECT_EQ(beam.Column(DEM::BeamLaw::PoissonRatio)[i], 0.25);
    EXPECT_EQ(beam.Column(DEM::BeamLaw::FailureStress)[i], 3e7);
    // E S / L with S = pi 0.24^2, L = 1 m.
    EXPECT_NEAR(beam.Column(DEM::BeamLaw::Axial)[i], 1e9 * M_PI * 0.24 * 0.24, 1e-6);
  }
}

TEST(PluginsConvertBondToBeam, OnlyTheGivenBondSetAndUnbreakableByDefault) {
  Case run(Chain(), Pre("<PlugIn Id=\"ConvertBondToBeam\" Bond3DSet=\"Second\" "
                        "YoungModulus=\"2e9\" RadiusRatio=\"1\" PoissonRatio=\"0.5\"/>"));
  DEM::DiscreteDomain& d = run.Run().Domain();
  const DEM::BondArrays& b = d.Bonds();
  const DEM::BeamLaw& beam = *d.FindBondLaw<DEM::BeamLaw>();
  EXPECT_EQ(b.LawName(0), "Plain");
  EXPECT_EQ(b.LawName(1), "Beam");
  EXPECT_NEAR(beam.Column(DEM::BeamLaw::Radius)[1], 0.4, 1e-15);
  EXPECT_EQ(beam.Column(DEM::BeamLaw::FailureStress)[1], 0.); // 0 = never breaks
}

TEST(PluginsConvertBondToBeam, NonPhysicalValuesAreRejectedAtTheirAttribute) {
  const struct {
    const char* attributes;
    const char* attribute;
    const char* message;
  } cases[] = {
      {"YoungModulus=\"-1e9\" RadiusRatio=\"0.6\" PoissonRatio=\"0.3\"", "YoungModulus",
       "must be positive"},
      {"YoungModulus=\"1e9\" RadiusRatio=\"0\" PoissonRatio=\"0.3\"", "RadiusRatio",
       "must be positive"},
      {"YoungModulus=\"1e9\" RadiusRatio=\"0.6\" PoissonRatio=\"0.6\"", "PoissonRatio",
       "(-1, 0.5]"},
      {"YoungModulus=\"1e9\" RadiusRatio=\"0.6\" PoissonRatio=\"-1\"", "PoissonRatio",
       "(-1, 0.5]"},
      {"YoungModulus=\"1e9\" RadiusRatio=\"0.6\" PoissonRatio=\"0.3\" FailureStress=\"-5\"",
       "FailureStress", "cannot be negative"},
  };
  for (const auto& c : cases) {
    Case run(Chain(), Pre(std::string("<PlugIn Id=\"ConvertBondToBeam\" ") + c.attributes + "/>"));
    const std::string error = run.Error();
    EXPECT_TRUE(Contains(error, "case.inp:")) << error;
    EXPECT_TRUE(Contains(error, std::string("'") + c.attribute + "'") ||
                Contains(error, c.attribute))
        << error;
    EXPECT_TRUE(Contains(error, c.message)) << error;
    EXPECT_TRUE(Contains(error, "hint:")) << error;
  }
}

TEST(PluginsConvertBondToSpring, SetsTheStiffnessOfTheSet) {
  Case run(Chain(), Pre("<PlugIn Id=\"ConvertBondToSpring\" Stiffness=\"1234.5\"/>"));
  DEM::DiscreteDomain& d = run.Run().Domain();
  for (std::uint32_t i = 0; i < 2; ++i) {
    EXPECT_EQ(d.Bonds().LawName(i), "Spring");
    EXPECT_EQ(DEM::SpringBond(d, i).GetStiffness(), 1234.5);
  }
  Case bad(Chain(), Pre("<PlugIn Id=\"ConvertBondToSpring\" Stiffness=\"0\"/>"));
  EXPECT_TRUE(Contains(bad.Error(), "must be positive"));
}

TEST(PluginsSetDensity, MassAndInertiaOfASphere) {
  Case run(Chain(), Pre("<PlugIn Id=\"SetDensity3D\" Density=\"1000\" Set=\"Middle\"/>"));
  const DEM::ElementArrays& e = run.Run().Domain().Elements();
  const double r = 0.3;
  const double mass = 1000. * 4. / 3. * M_PI * r * r * r; // 113.097 kg
  EXPECT_NEAR(e.mass[1], mass, 1e-12 * mass);
  // 2/5 m r^2 (GAP-14: docs/decisions.md, Strain energy).
  EXPECT_NEAR(e.inertia[1], 0.4 * mass * r * r, 1e-12 * mass * r * r);
  EXPECT_EQ(e.density[1], 1000.);
  // The other elements keep 2500 kg/m^3.
  EXPECT_NEAR(e.mass[0], 2500. * 4. / 3. * M_PI * 0.125, 1e-9);
  Case bad(Chain(), Pre("<PlugIn Id=\"SetDensity\" Density=\"-3\"/>"));
  EXPECT_TRUE(Contains(bad.Error(), "Density"));
}

// Rigid velocity about the set's centroid: the chain's centroid is (1, 0, 0), so with V = (1, 0, 0)
// and Omega = (0, 0, 2) the ends move at V -/+ (0, 2, 0); the kinetic energy is summed again.
TEST(PluginsSetVelocity, RigidVelocityAboutTheCentroid) {
  Case run(Chain(), Pre("<PlugIn Id=\"SetVelocity3D\" VelocityX=\"1\" AngularVelocityZ=\"2\"/>"));
  const DEM::DiscreteDomain& d = run.Run().Domain();
  const DEM::ElementArrays& e = d.Elements();
  const Eigen::Vector3d expected[3] = {{1., -2., 0.}, {1., 0., 0.}, {1., 2., 0.}};
  double kinetic = 0.;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR((e.velocity.Get(i) - expected[i]).norm(), 0., 1e-15) << i;
    EXPECT_NEAR((e.angularVelocity.Get(i) - Eigen::Vector3d(0., 0., 2.)).norm(), 0., 1e-15);
    kinetic += 0.5 * e.mass[i] * expected[i].squaredNorm() + 0.5 * e.inertia[i] * 4.; // eq D.8
  }
  EXPECT_NEAR(d.energy.Kinetic(), kinetic, 1e-12 * kinetic);
  // A set: only its elements move.
  Case middle(Chain(), Pre("<PlugIn Id=\"SetVelocity\" Set=\"Middle\" VelocityY=\"3\"/>"));
  const DEM::ElementArrays& m = middle.Run().Domain().Elements();
  EXPECT_EQ(m.velocity.Get(0).norm(), 0.);
  EXPECT_EQ(m.velocity.Get(1).y(), 3.);
  Case bad(Chain(), Pre("<PlugIn Id=\"SetVelocity\" Set=\"Nowhere\"/>"));
  EXPECT_TRUE(Contains(bad.Error(), "Nowhere"));
}

TEST(PluginsComputeOptimalTimeStep, RatioTimesTheCriticalStepOfATwoElementBeam) {
  DEM::DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 0.5, 1000.);
  d.AddSphere({1., 0., 0.}, 0.5, 1000.);
  d.AddBond(0, 1);
  Case run(d, General(0, 1e-3) +
                  Phase("PreProcessing",
                        {"<PlugIn Id=\"ConvertBondToBeam\" YoungModulus=\"1e9\" "
                         "RadiusRatio=\"0.5\" PoissonRatio=\"0.3\"/>",
                         "<PlugIn Id=\"ComputeOptimalTimeStep3D\" Ratio=\"0.14\"/>"}));
  const double dt = run.Run().Domain().timeStep;

  // By hand (thesis §3.2): r_mu = 0.25, L = 1, E = 1e9, nu = 0.3.
  const double E = 1e9, L = 1., rb = 0.25, nu = 0.3;
  const double S = M_PI * rb * rb, I = M_PI * std::pow(rb, 4) / 4., Io = 2. * I;
  const double G = E / (2. * (1. + nu));
  const double kAxial = E * S / L, kTransverse = 12. * E * I / (L * L * L);
  const double kBending = 4. * E * I / L, kTorsion = G * Io / L;
  const double m = 1000. * 4. / 3. * M_PI * 0.125, inertia = 0.4 * m * 0.25;
  const double tLinear = std::sqrt(m / std::max(kAxial, kTransverse));     // 1.633e-3 s
  const double tAngular = std::sqrt(inertia / std::max(kBending, kTorsion)); // 2.066e-3 s
  const double expected = 0.14 * std::min(tLinear, tAngular);
  EXPECT_NEAR(dt, expected, 1e-12 * expected);
  EXPECT_NEAR(dt, 0.14 * 1.632993161855452e-3, 1e-12); // sqrt(m/(ES/L)) = sqrt(8/3) 1e-3
}

TEST(PluginsComputeOptimalTimeStep, NoStiffnessAndBadRatioAreErrors) {
  Case plain(Chain(), Pre("<PlugIn Id=\"ComputeOptimalTimeStep\"/>"));
  const std::string error = plain.Error();
  EXPECT_TRUE(Contains(error, "no bond has a stiffness")) << error;
  EXPECT_TRUE(Contains(error, "ConvertBondToBeam")) << error;
  for (const char* ratio : {"0", "-0.1", "2.5"}) {
    Case bad(Chain(), Pre(std::string("<PlugIn Id=\"ComputeOptimalTimeStep\" Ratio=\"") + ratio +
                          "\"/>"));
    const std::string e = bad.Error();
    EXPECT_TRUE(Contains(e, "Ratio")) << e;
    EXPECT_TRUE(Contains(e, "(0, 2)")) << e;
  }
}
