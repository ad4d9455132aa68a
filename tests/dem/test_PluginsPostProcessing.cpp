// The equivalent cylinder, the sensors and the post-processing plugins (ComputeElasticProperties,
// CalculusInfo, SaveDomain, UpdateDiscreteShape), on a hand-made configuration.

#include "test_PluginsSupport.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/EquivalentCylinder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace PluginsTest;

namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double Number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

// Eight spheres of radius 0.1 drawn as a cylinder along x:
//   xMin   = {0, 1}: (0, +-0.5, 0)        xMax = {2, 3}: (2, +-0.5, 0)
//   radius = {4..7}: (1, +-1, 0), (1, 0, +-1)
// so L0 = 2 - 0 + 2(0.1) = 2.2 and R0 = 1 + 0.1 = 1.1 (thesis eqs 3.8-3.9, GAP-9:
// docs/decisions.md, Sample construction). The current placement stretches xMax by +0.01
// along x, pulls the lateral elements in to a distance 0.999 from the axis, and translates
// everything by (0, 0.2, -0.3), so L = 2.21 and R = 1.099.
// Element 4 starts turned 0.4 rad about y; all radius elements are turned by the rotation
// vector (0, 0, 0.3). A spring (k = 1000 N/m) ties 4 and 5 (rest length 2, now 1.998) and a
// broken bond ties 6 and 7. Element set Top = {2}.
const Eigen::Vector3d shift(0., 0.2, -0.3);

DEM::DiscreteDomain Cylinder() {
  DEM::DiscreteDomain d;
  const Eigen::Quaterniond q0(std::cos(0.2), 0., std::sin(0.2), 0.);
  const Eigen::Quaterniond turn(std::cos(0.15), 0., 0., std::sin(0.15));
  const Eigen::Vector3d initial[8] = {{0., 0.5, 0.}, {0., -0.5, 0.}, {2., 0.5, 0.}, {2., -0.5, 0.},
                                      {1., 1., 0.},  {1., -1., 0.},  {1., 0., 1.},  {1., 0., -1.}};
  for (int i = 0; i < 8; ++i)
    d.AddSphere(initial[i], 0.1, 1000., i == 4 ? q0 : Eigen::Quaterniond::Identity());
  d.AddBond(4, 5);
  d.AddBond(6, 7);
  d.Break(1);
  DEM::ElementArrays& e = d.Elements();
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d p = initial[i];
    if (i == 2 || i == 3) p.x() += 0.01;
    if (i >= 4) {
      p.y() *= 0.999;
      p.z() *= 0.999;
      e.orientation.Set(i, turn * e.orientation.Get(i));
    }
    e.position.Set(i, p + shift);
  }
  DEM::ElementSet& xMin = d.CreateElementSet("xMin");
  xMin.Add(0);
  xMin.Add(1);
  DEM::ElementSet& xMax = d.CreateElementSet("xMax");
  xMax.Add(2);
  xMax.Add(3);
  DEM::ElementSet& radius = d.CreateElementSet("radius");
  for (std::uint32_t i = 4; i < 8; ++i) radius.Add(i);
  d.CreateElementSet("Top").Add(2);
  return d;
}

} // namespace

TEST(PluginsEquivalentCylinder, InitialAndCurrentCylindersByHand) {
  const DEM::DiscreteDomain d = Cylinder();
  const DEM::EquivalentCylinder c0 =
      DEM::EquivalentCylinder::Compute(d, "xMin", "xMax", "radius", true);
  EXPECT_NEAR(c0.length, 2.2, 1e-14);
  EXPECT_NEAR(c0.radius, 1.1, 1e-14);
  EXPECT_LT((c0.axisOrigin - Eigen::Vector3d(-0.1, 0., 0.)).norm(), 1e-15);
  EXPECT_NEAR(c0.volume, M_PI * 1.1 * 1.1 * 2.2, 1e-13);
  // The axis follows the translated cross-section centroid (GAP-9: docs/decisions.md, Sample
  // construction).
  const DEM::EquivalentCylinder c =
      DEM::EquivalentCylinder::Compute(d, "Cylinder-xMin", "Cylinder-xMax", "radius", false);
  EXPECT_NEAR(c.length, 2.21, 1e-14);
  EXPECT_NEAR(c.radius, 1.099, 1e-14);
  EXPECT_LT((c.axisOrigin - Eigen::Vector3d(-0.1, 0.2, -0.3)).norm(), 1e-15);
  EXPECT_THROW(DEM::EquivalentCylinder::Compute(d, "xMin", "xMax", "nowhere", false), Util::Error);
}

TEST(PluginsComputeElasticProperties, YoungModulusAndPoissonRatioByHand) {
  // E_M = (F/S0)(L0/dL), nu_M = -(dR/R0)(L0/dL) with F = 500 N, L0 = 2.2, dL = 0.01,
  // R0 = 1.1, dR = -0.001 (thesis eqs 3.11-3.12).
  const double expectedE = 500. / (M_PI * 1.1 * 1.1) * (2.2 / 0.01); // 28937.6 Pa
  const double expectedNu = (0.001 / 1.1) * (2.2 / 0.01);             // 0.2
  for (const char* plugin : {"<PlugIn Id=\"ComputeElasticProperties\"/>",
                             "<PlugIn Id=\"ComputeElasticProperties3D\" LoadId=\"Back\"/>"}) {
    Case run(Cylinder(), General(0, 0.) + Phase("PostProcessing", {plugin}) + R"(
 <Load Id="Front" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="500" Y="0" Z="0"/></TotalForce>
 </Load>
 <Load Id="Back" DiscreteElement3DSetId="xMin">
   <TotalForce><Vector3D X="-500" Y="0" Z="0"/></TotalForce>
 </Load>)");
    const std::map<std::string, std::string>& results = run.Run().Results();
    EXPECT_NEAR(Number(results.at("young_modulus")), expectedE, 1e-9 * expectedE) << plugin;
    EXPECT_NEAR(Number(results.at("poisson_ratio")), expectedNu, 1e-9) << plugin;
    EXPECT_NEAR(Number(results.at("L0")), 2.2, 1e-14);
    EXPECT_NEAR(Number(results.at("R0")), 1.1, 1e-14);
    EXPECT_NEAR(Number(results.at("dL")), 0.01, 1e-13);
    EXPECT_NEAR(Number(results.at("dR")), -0.001, 1e-13);
    EXPECT_EQ(Number(results.at("force")), 500.);
  }
}

TEST(PluginsComputeElasticProperties, GaugeSectionOfAUniformStrainByHand) {
  // A lattice cylinder of 30 x 9 x 9 spacings stretched uniformly by 1e-4 with nu = 0.25:
  // gauge_young_modulus = F / (pi R0^2) / 1e-4 and gauge_poisson_ratio = 0.25 exactly,
  // whatever the ends do (here they move with the same field).
  DEM::DiscreteDomain d;
  const double r = 0.1, strain = 1e-4, nu = 0.25;
  DEM::ElementSet& xMin = d.CreateElementSet("xMin");
  DEM::ElementSet& xMax = d.CreateElementSet("xMax");
  DEM::ElementSet& radius = d.CreateElementSet("radius");
  for (int i = 0; i < 30; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 4; ++k) {
        if (j * j + k * k > 16) continue;
        const Eigen::Vector3d p(2. * r * i, 2. * r * j, 2. * r * k);
        const std::uint32_t id = d.AddSphere(p, r, 1000.);
        if (i == 0) xMin.Add(id);
        if (i == 29) xMax.Add(id);
        if (j * j + k * k > 9) radius.Add(id);
      }
  d.ResetReferenceState();
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) {
    const Eigen::Vector3d p = d.Elements().initialPosition.Get(i);
    d.Elements().position.Set(i, p + strain * Eigen::Vector3d(p.x(), -nu * p.y(), -nu * p.z()));
  }
  Case run(d, General(0, 0.) + Phase("PostProcessing", {"<PlugIn Id=\"ComputeElasticProperties\"/>"}) +
                  R"(
 <Load Id="Front" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="500" Y="0" Z="0"/></TotalForce>
 </Load>)");
  const std::map<std::string, std::string>& results = run.Run().Results();
  const double r0 = Number(results.at("R0")), expectedE = 500. / (M_PI * r0 * r0) / strain;
  EXPECT_NEAR(Number(results.at("gauge_young_modulus")), expectedE, 1e-9 * expectedE);
  EXPECT_NEAR(Number(results.at("gauge_poisson_ratio")), nu, 1e-9);
  EXPECT_NEAR(Number(results.at("gauge_axial_strain")), strain, 1e-12);
  // The 8-sphere cylinder is too short for the slabs: no gauge figures, the others stay.
  Case small(Cylinder(), General(0, 0.) + Phase("PostProcessing", {"<PlugIn Id=\"ComputeElasticProperties\"/>"}) + R"(
 <Load Id="Front" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="500" Y="0" Z="0"/></TotalForce>
 </Load>)");
  const std::map<std::string, std::string>& few = small.Run().Results();
  EXPECT_EQ(few.count("gauge_young_modulus"), 0u);
  EXPECT_EQ(few.count("young_modulus"), 1u);
}

TEST(PluginsComputeElasticProperties, MissingLoadOrSetIsReportedBeforeTheRun) {
  const std::string plugin = "<PlugIn Id=\"ComputeElasticProperties\"/>";
  Case noLoad(Cylinder(), General(0, 0.) + Phase("PostProcessing", {plugin}));
  EXPECT_TRUE(Contains(noLoad.Error(), "no <Load>"));
  Case noSet(Cylinder(), General(0, 0.) +
                             Phase("PostProcessing", {"<PlugIn Id=\"ComputeElasticProperties\" "
                                                      "RadiusSet=\"Lateral\"/>"}) +
                             R"(
 <Load Id="Front" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="500" Y="0" Z="0"/></TotalForce>
 </Load>)");
  const std::string error = noSet.Error();
  EXPECT_TRUE(Contains(error, "Lateral")) << error;
  EXPECT_TRUE(Contains(error, "cannot start")) << error;
}

TEST(PluginsWriteSensors, HeaderColumnsAndValuesOfAKnownState) {
  Case run(Cylinder(),
           General(2, 1e-3) +
               Phase("PreProcessing", {"<PlugIn Id=\"ConvertBondToSpring\" Stiffness=\"1000\"/>"}) +
               Phase("Processing",
                     {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyLoad\"/>",
                      "<PlugIn Id=\"ApplyBondLoad\" ComputeDeformationEnergy=\"yes\"/>",
                      R"(<PlugIn Id="WriteSensors3D">
    <Sensor Type="MeanDisplacement" Set="xMax"/>
    <Sensor Type="MeanRotation" Set="radius"/>
    <Sensor Type="TotalForce" Set="Cylinder-xMax"/>
    <Sensor Type="TotalTorque" Set="xMax" Id="Face"/>
    <Sensor Type="Energy"/>
    <Sensor Type="BrokenBonds"/>
    <Sensor Type="EquivalentLength"/>
    <Sensor Type="EquivalentRadius"/>
  </PlugIn>)"}) +
               R"(
 <Load Id="Pull" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="10" Y="0" Z="0"/></TotalForce>
 </Load>
 <Load Id="Lift" DiscreteElement3DSetId="Top">
   <TotalForce><Vector3D X="0" Y="0" Z="4"/></TotalForce>
 </Load>)");
  run.Run();
  const std::vector<std::string> lines = Lines(ReadText(run.OutDir() + "/Sensors.txt"));
  ASSERT_EQ(lines.size(), 3u); // header + iterations 0 and 1
  const std::vector<std::string> expectedHeader = {
      "Iteration[-]",          "Time[s]",
      "xMax_DisplacementX[m]", "xMax_DisplacementY[m]",
      "xMax_DisplacementZ[m]", "radius_RotationX[rad]",
      "radius_RotationY[rad]", "radius_RotationZ[rad]",
      "Cylinder-xMax_ForceX[N]", "Cylinder-xMax_ForceY[N]",
      "Cylinder-xMax_ForceZ[N]", "Face_TorqueX[N.m]",
      "Face_TorqueY[N.m]",     "Face_TorqueZ[N.m]",
      "Energy_Kinetic[J]",     "Energy_Tension[J]",
      "Energy_Bending[J]",     "Energy_Torsion[J]",
      "Energy_Spring[J]",      "Energy_ExternalWork[J]",
      "Global_BrokenBonds[-]", "Cylinder_EquivalentLength[m]",
      "Cylinder_EquivalentRadius[m]"};
  EXPECT_EQ(Fields(lines[0]), expectedHeader);

  // By hand. Forces: xMax elements get (5, 0, 0) each, element 2 also (0, 0, 4). Torque about
  // the xMax centroid (2.01, 0.2, -0.3): element 2 at +0.5 y gives (0.5 y) x (5, 0, 4) =
  // (2, 0, -2.5), element 3 at -0.5 y gives (0, 0, 2.5). Spring: 1/2 1000 (1.998 - 2)^2.
  const double expected[] = {0.,     0.,    0.01, 0.2, -0.3, 0., 0., 0.3, 10., 0., 4., 2., 0., 0.,
                             0.,     0.,    0.,   0.,  2e-3, 0., 1., 2.21, 1.099};
  for (int row = 1; row <= 2; ++row) {
    const std::vector<std::string> fields = Fields(lines[row]);
    ASSERT_EQ(fields.size(), expectedHeader.size());
    EXPECT_EQ(fields[0], std::to_string(row - 1));
    EXPECT_NEAR(Number(fields[1]), (row - 1) * 1e-3, 1e-18);
    for (std::size_t c = 2; c < fields.size(); ++c)
      EXPECT_NEAR(Number(fields[c]), expected[c], 1e-12) << expectedHeader[c] << " row " << row;
  }
  // Full precision: %.17g reads back exactly.
  const std::vector<std::string> fields = Fields(lines[1]);
  EXPECT_EQ(Number(fields[2]), (2. + 0.01) - 2.) << fields[2];
}

TEST(PluginsWriteSensors, UpdateDiscreteShapeFeedsTheCylinderSensorsAndMissingSetsWarn) {
  Case run(Cylinder(), General(1, 1e-3) +
                           Phase("Processing",
                                 {"<PlugIn Id=\"UpdateDiscreteShape3D\" RadiusSet=\"radius\"/>",
                                  R"(<PlugIn Id="WriteSensors" File="Shape.txt">
    <Sensor Type="EquivalentLength"/><Sensor Type="EquivalentRadius" Id="R"/>
  </PlugIn>)"}));
  run.Run();
  const std::vector<std::string> lines = Lines(ReadText(run.OutDir() + "/Shape.txt"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "Iteration[-]\tTime[s]\tCylinder_EquivalentLength[m]\tR_EquivalentRadius[m]");
  const std::vector<std::string> row = Fields(lines[1]);
  EXPECT_NEAR(Number(row[2]), 2.21, 1e-14);
  EXPECT_NEAR(Number(row[3]), 1.099, 1e-14);

  // Without the face sets UpdateDiscreteShape is harmless and the sensors write NaN.
  DEM::DiscreteDomain bare;
  bare.AddSphere({0., 0., 0.}, 0.1, 1000.);
  Case missing(bare, General(1, 1e-3) +
                         Phase("Processing", {"<PlugIn Id=\"UpdateDiscreteShape\"/>",
                                              R"(<PlugIn Id="WriteSensors">
    <Sensor Type="EquivalentLength"/>
  </PlugIn>)"}));
  missing.Run();
  const std::vector<std::string> bareLines = Lines(ReadText(missing.OutDir() + "/Sensors.txt"));
  ASSERT_EQ(bareLines.size(), 2u);
  EXPECT_TRUE(std::isnan(Number(Fields(bareLines[1])[2]))) << bareLines[1];
}

TEST(PluginsWriteSensors, InputErrorsNameTheSensor) {
  const auto errorOf = [](const std::string& sensor) {
    Case run(Cylinder(), General(1, 1e-3) +
                             Phase("Processing", {"<PlugIn Id=\"WriteSensors\">" + sensor +
                                                  "</PlugIn>"}));
    return run.Error();
  };
  std::string e = errorOf("<Sensor Type=\"MeanDisplacment\" Set=\"xMax\"/>");
  EXPECT_TRUE(Contains(e, "unknown sensor type 'MeanDisplacment'")) << e;
  EXPECT_TRUE(Contains(e, "did you mean 'MeanDisplacement'")) << e;
  e = errorOf("<Sensor Type=\"TotalForce\"/>");
  EXPECT_TRUE(Contains(e, "needs the element set")) << e;
  e = errorOf("<Sensor Type=\"Energy\" Set=\"xMax\"/>");
  EXPECT_TRUE(Contains(e, "takes no Set")) << e;
  e = errorOf("<Sensor Type=\"TotalForce\" Set=\"xMax\"/>"
              "<Sensor Type=\"TotalForce\" Set=\"xMax\"/>");
  EXPECT_TRUE(Contains(e, "a second column 'xMax_ForceX[N]'")) << e;
  e = errorOf("<Sensor Type=\"TotalForce\" Set=\"Nowhere\"/>");
  EXPECT_TRUE(Contains(e, "Nowhere")) << e;
  EXPECT_TRUE(Contains(e, "case.inp:")) << e;
}

TEST(PluginsSaveDomain, FilesAreNamedByZeroPaddedIterationAndLoad) {
  Case run(Cylinder(), General(20, 1e-3) +
                           Phase("Processing", {"<PlugIn Id=\"SaveDomain3D\" IterLoop=\"10\"/>",
                                                "<PlugIn Id=\"SaveDomain\" Name=\"Packed\" "
                                                "Compress=\"yes\" IterLoop=\"20\"/>"}));
  run.Run();
  for (int iteration : {0, 10}) {
    char name[40];
    std::snprintf(name, sizeof name, "/Domain_%08d.gdd", iteration);
    const std::string path = run.OutDir() + name;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const DEM::DiscreteDomain saved = DEM::DomainFile::Load(path);
    EXPECT_EQ(saved.iteration, iteration);
    EXPECT_EQ(saved.ElementCount(), 8u);
  }
  EXPECT_FALSE(std::filesystem::exists(run.OutDir() + "/Domain_00000020.gdd"));
  EXPECT_EQ(DEM::DomainFile::Load(run.OutDir() + "/Packed_00000000.gdd").ElementCount(), 8u);
}

TEST(PluginsCalculusInfo, RecordsTheRunInformation) {
  Case run(Cylinder(), General(5, 1e-3) + Phase("Processing", {"<PlugIn Id=\"ResetLoad\"/>"}) +
                           Phase("PostProcessing", {"<PlugIn Id=\"CalculusInfo\"/>"}));
  const std::map<std::string, std::string>& results = run.Run().Results();
  EXPECT_EQ(Number(results.at("iterations")), 5.);
  EXPECT_EQ(Number(results.at("elements")), 8.);
  EXPECT_EQ(Number(results.at("bonds")), 2.);
  EXPECT_EQ(Number(results.at("broken_bonds")), 1.);
  EXPECT_GE(Number(results.at("wall_time_s")), 0.);
  EXPECT_GT(Number(results.at("ns_per_element_step")), 0.);
  EXPECT_GE(Number(results.at("openmp_threads")), 1.);
  EXPECT_TRUE(Contains(results.at("compiler"), "gcc") || Contains(results.at("compiler"), "clang"));
  EXPECT_TRUE(Contains(results.at("os"), "Linux")) << results.at("os");
}

TEST(PluginsEndToEnd, QuasiStaticTensionOfABeamChainGivesTheSeriesModulus) {
  // The thesis's Tension.inp (Appendix B.8), made well-formed, on a 5-sphere chain (radius 0.5,
  // spacing 1), xMin clamped, a total force on xMax, with Cundall damping until static. By hand:
  // each beam (E = 1e9, r_mu = 0.25, L = 1) stretches by F/(E S_mu), so dL = 4 F/(E S_mu);
  // L0 = 4 + 2(0.5) = 5, R0 = 0 + 0.5 (every element is on the axis) and
  //   E_M = F/(pi R0^2) L0/dL = E (S_mu / pi R0^2)(5/4) = 1e9 (1/4)(5/4) = 3.125e8 Pa, nu_M = 0.
  DEM::DiscreteDomain d;
  for (int i = 0; i < 5; ++i) d.AddSphere({double(i), 0., 0.}, 0.5, 1000.);
  for (std::uint32_t i = 0; i < 4; ++i) d.AddBond(i, i + 1);
  d.CreateElementSet("xMin").Add(0);
  d.CreateElementSet("xMax").Add(4);
  DEM::ElementSet& lateral = d.CreateElementSet("radius");
  for (std::uint32_t i = 0; i < 5; ++i) lateral.Add(i);
  Case run(d, General(6000, 0.) +
                  Phase("PreProcessing",
                        {"<PlugIn Id=\"ConvertBondToBeam3D\" Bond3DSet=\"Global\" "
                         "YoungModulus=\"1e9\" RadiusRatio=\"0.5\" PoissonRatio=\"0.3\" "
                         "FailureStress=\"100e9\"/>",
                         "<PlugIn Id=\"ComputeOptimalTimeStep3D\" Ratio=\"0.14\"/>"}) +
                  Phase("Processing",
                        {"<PlugIn Id=\"Check3D\"/>", "<PlugIn Id=\"ResetLoad3D\"/>",
                         "<PlugIn Id=\"ApplyLoad3D\"/>",
                         "<PlugIn Id=\"ApplyBondLoad3D\" ComputeDeformationEnergy=\"yes\"/>",
                         R"(<PlugIn Id="WriteSensors" IterLoop="1000">
    <Sensor Type="MeanDisplacement" Set="xMax"/><Sensor Type="Energy"/>
  </PlugIn>)",
                         "<PlugIn Id=\"ApplyLocalDamping\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationLinear3D\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationAngular3D\"/>",
                         "<PlugIn Id=\"ApplyBoundaryCondition3D\"/>",
                         "<PlugIn Id=\"UpdateDiscreteShape3D\" IterLoop=\"100\"/>",
                         "<PlugIn Id=\"SaveDomain3D\" IterLoop=\"3000\"/>"}) +
                  Phase("PostProcessing", {"<PlugIn Id=\"ComputeElasticProperties\"/>",
                                           "<PlugIn Id=\"CalculusInfo\"/>"}) +
                  R"(
 <MathFunction Id="TensionRamp">
   <RampAndConstant Limit="1000." Constant="1.e4" VariableRef="Iteration"/>
 </MathFunction>
 <Load Id="TensionRampLoading" DiscreteElement3DSetId="Cylinder-xMax">
   <TotalForce><Vector3D X="TensionRamp" Y="0." Z="0."/></TotalForce>
 </Load>
 <BoundaryCondition Id="Fix" DiscreteElement3DSetId="Cylinder-xMin">
   <Displacement>
     <Vector3D X="0." Y="0." Z="0."/>
     <Quaternion3D Qx="0." Qy="0." Qz="0." Qreal="1.0"/>
   </Displacement>
 </BoundaryCondition>)");
  DEM::ComputeProblem& problem = run.Run();
  const std::map<std::string, std::string>& results = problem.Results();
  EXPECT_NEAR(Number(results.at("young_modulus")), 3.125e8, 1e-6 * 3.125e8);
  EXPECT_NEAR(Number(results.at("poisson_ratio")), 0., 1e-12);
  EXPECT_NEAR(Number(results.at("L0")), 5., 1e-14);
  EXPECT_NEAR(Number(results.at("R0")), 0.5, 1e-14);
  EXPECT_EQ(Number(results.at("iterations")), 6000.);
  // Static: the strain energy is 1/2 F dL; the slow ramp put in about as much work (a little
  // more, the damping dissipated the rest); the motion has died out, the clamped element
  // included (ApplyBoundaryCondition corrects the kinetic energy with the imposed velocity).
  const DEM::EnergyAccount& energy = problem.Domain().energy;
  const double strain = 0.5 * 1e4 * Number(results.at("dL"));
  EXPECT_NEAR(energy.tension, strain, 1e-6 * strain);
  EXPECT_GE(energy.externalWork, energy.tension);
  EXPECT_LT(energy.externalWork, 1.05 * energy.tension);
  EXPECT_LT(energy.Kinetic(), 1e-12 * energy.tension);
  EXPECT_EQ(Lines(ReadText(run.OutDir() + "/Sensors.txt")).size(), 7u); // header + 6 rows
  EXPECT_TRUE(std::filesystem::exists(run.OutDir() + "/Domain_00003000.gdd"));
}
