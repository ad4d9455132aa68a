// The Processing plugins: ApplyLoad, ApplyBoundaryCondition, ApplyLocalDamping, Check, each
// against an independent hand computation.

#include "test_PluginsSupport.hpp"

#include "GranOO/DEM/ContactLaw.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>

#include <cmath>
#include <filesystem>
#include <limits>

using namespace PluginsTest;

namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Test-only: sets the x velocity of element Element to NaN at iteration At.
class TestPluginsPoison : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    at_ = element.Get<int>("At");
    element_ = element.Get<int>("Element");
  }
  void Run(DEM::ComputeProblem& problem) override {
    if (problem.Domain().iteration == at_)
      problem.Domain().Elements().velocity.x[element_] = std::numeric_limits<double>::quiet_NaN();
  }

private:
  int at_ = 0, element_ = 0;
};

} // namespace

GRANOO_REGISTER_PLUGIN(TestPluginsPoison, "TestPluginsPoison", ({}),
                       "Puts a NaN in a velocity (test only)",
                       ({{"At", "int", std::nullopt, "", "iteration"},
                         {"Element", "int", std::nullopt, "", "element index"}}))

namespace {

// Four unbonded spheres on x (radius 0.25, spacing 1); xMax = {1, 2, 3}, Lone = {0}.
DEM::DiscreteDomain FourSpheres() {
  DEM::DiscreteDomain d;
  for (int i = 0; i < 4; ++i) d.AddSphere({double(i), 0., 0.}, 0.25, 1000.);
  DEM::ElementSet& face = d.CreateElementSet("xMax");
  for (std::uint32_t i : {1u, 2u, 3u}) face.Add(i);
  d.CreateElementSet("Lone").Add(0);
  return d;
}

// Two spheres, radius 0.1, at x = 0 and 1, tied by a bond; sets A = {0}, B = {1}.
DEM::DiscreteDomain Pair() {
  DEM::DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 0.1, 1000.);
  d.AddSphere({1., 0., 0.}, 0.1, 1000.);
  d.AddBond(0, 1);
  d.CreateElementSet("A").Add(0);
  d.CreateElementSet("B").Add(1);
  return d;
}

const char* const fixA = R"(
 <BoundaryCondition Id="Fix" DiscreteElement3DSetId="A">
   <Displacement><Vector3D X="0" Y="0" Z="0"/></Displacement>
 </BoundaryCondition>)";

} // namespace

TEST(PluginsApplyLoad, EachElementOfTheSetGetsTheTotalForceOverN) {
  Case run(FourSpheres(),
           General(1, 1e-3) +
               Phase("Processing",
                     {"<PlugIn Id=\"ResetLoad3D\"/>", "<PlugIn Id=\"ApplyLoad3D\"/>"}) +
               R"(
 <Load Id="Pull" DiscreteElement3DSetId="Cylinder-xMax">
   <TotalForce><Vector3D X="3" Y="-6" Z="9"/></TotalForce>
 </Load>)");
  const DEM::ElementArrays& e = run.Run().Domain().Elements();
  for (std::uint32_t i : {1u, 2u, 3u}) // thesis eq 3.10: F/n with n = 3
    EXPECT_EQ(e.force.Get(i), Eigen::Vector3d(1., -2., 3.)) << i;
  EXPECT_EQ(e.force.Get(0), Eigen::Vector3d::Zero());
}

// Plugins that divide by a count refuse an empty set or domain before the first step, saying
// which set or that the domain is empty.
TEST(PluginsEmpty, EmptySetsAndDomainsGiveClearErrors) {
  DEM::DiscreteDomain withEmptySet = FourSpheres();
  withEmptySet.CreateElementSet("None");
  const DEM::DiscreteDomain empty;
  auto errorOf = [](const DEM::DiscreteDomain& d, double dt, const char* phase,
                    const std::string& plugin, const std::string& more = "") {
    return Case(d, General(1, dt) + Phase(phase, {plugin}) + more).Error();
  };
  const std::string load = R"(
 <Load Id="Pull" DiscreteElement3DSetId="None">
   <TotalForce><Vector3D X="3" Y="0" Z="0"/></TotalForce>
 </Load>)";
  EXPECT_TRUE(Contains(errorOf(withEmptySet, 1e-3, "Processing", "<PlugIn Id=\"ApplyLoad\"/>", load),
                       "the element set 'None' of Load 'Pull' is empty"));
  auto sensor = [](const std::string& type, const std::string& set) {
    return "<PlugIn Id=\"WriteSensors\"><Sensor Type=\"" + type + "\" Set=\"" + set +
           "\"/></PlugIn>";
  };
  for (const char* type : {"MeanDisplacement", "MeanRotation", "TotalForce", "TotalTorque"})
    EXPECT_TRUE(Contains(errorOf(withEmptySet, 1e-3, "Processing", sensor(type, "None")),
                         "the element set 'None' is empty"))
        << type;
  EXPECT_TRUE(Contains(errorOf(empty, 1e-3, "Processing", sensor("MeanDisplacement", "Global")),
                       "the element set 'Global' is empty"));
  EXPECT_TRUE(Contains(errorOf(empty, 0., "PreProcessing",
                               "<PlugIn Id=\"ComputeOptimalTimeStep\" Ratio=\"0.1\"/>"),
                       "the domain has no element"));
}

// An output that cannot fit on the disk is refused before anything is written: 1e18 saves of
// the domain, each about DomainFile::EstimatedSize.
TEST(PluginsDiskSpace, ARunThatWouldFillTheDiskIsRefusedUpFront) {
  Case run(FourSpheres(), General(1000000000000000000L, 1e-3) +
                              Phase("Processing", {"<PlugIn Id=\"SaveDomain\"/>",
                                                   "<PlugIn Id=\"SaveVTK\" IterLoop=\"10\"/>"}));
  const std::string error = run.Error();
  EXPECT_TRUE(Contains(error, "this run would write about ")) << error;
  EXPECT_TRUE(Contains(error, "plugin 'SaveDomain' alone 1e+18 times")) << error;
  EXPECT_TRUE(Contains(error, "larger IterLoop")) << error;
  EXPECT_FALSE(std::filesystem::exists(run.OutDir())); // nothing written
  // The same plugins over 10 iterations fit.
  Case small(FourSpheres(), General(10, 1e-3) +
                                Phase("Processing", {"<PlugIn Id=\"SaveDomain\"/>",
                                                     "<PlugIn Id=\"SaveVTK\" IterLoop=\"10\"/>"}));
  EXPECT_EQ(small.Error(), "<no error>");
}

TEST(PluginsApplyLoad, ExternalWorkIsTheTrapezoidalRuleOnEachElementsPath) {
  // Two free spheres of different masses share a ramp F_n = 2 n N along x.
  DEM::DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 0.1, 1000.);
  d.AddSphere({0., 5., 0.}, 0.2, 1000.);
  const int n = 40;
  const double dt = 1e-2;
  Case run(d, General(n, dt) +
                  Phase("Processing", {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyLoad\"/>",
                                       "<PlugIn Id=\"IntegrateAccelerationLinear\"/>"}) +
                  R"(
 <MathFunction Id="Ramp"><Linear Slope="2"/></MathFunction>
 <Load Id="Push" DiscreteElement3DSetId="Global">
   <TotalForce><Vector3D X="Ramp" Y="0" Z="0"/></TotalForce>
 </Load>)");
  const double work = run.Run().Domain().energy.externalWork;

  // By hand: velocity Verlet per element (thesis eqs 2.1-2.3) and W = sum 1/2 (f_{k-1} + f_k)
  // (x_k - x_{k-1}) with f = F/2 on each element.
  double expected = 0.;
  for (const double radius : {0.1, 0.2}) {
    const double m = 1000. * 4. / 3. * M_PI * radius * radius * radius;
    double x = 0., v = 0., a = 0., previousX = 0., previousF = 0.;
    for (int k = 0; k < n; ++k) {
      const double f = 2. * k / 2.;
      if (k > 0) expected += 0.5 * (previousF + f) * (x - previousX);
      previousF = f;
      previousX = x;
      const double accel = f / m;
      v += 0.5 * dt * (a + accel);
      x += dt * v + 0.5 * dt * dt * accel;
      a = accel;
    }
  }
  EXPECT_GT(expected, 0.);
  EXPECT_NEAR(work, expected, 1e-12 * expected);
}

TEST(PluginsApplyBoundaryCondition, DisplacementRampsAreImposedAtTimeTPlusDt) {
  const int n = 7;
  const double dt = 0.5e-3;
  Case run(FourSpheres(),
           General(n, dt) +
               Phase("Processing",
                     {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                      "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                      "<PlugIn Id=\"ApplyBoundaryCondition3D\"/>"}) +
               R"(
 <MathFunction Id="Ramp"><Linear Slope="1e-3"/></MathFunction>
 <MathFunction Id="Down"><Linear Slope="-4" VariableRef="Time"/></MathFunction>
 <BoundaryCondition Id="Move" DiscreteElement3DSetId="Lone">
   <Displacement><Vector3D X="Ramp" Y="0" Z="Down"/></Displacement>
 </BoundaryCondition>)");
  const DEM::DiscreteDomain& domain = run.Run().Domain();
  const DEM::ElementArrays& e = domain.Elements();
  // After n steps the state is that of iteration n: d = (1e-3 n, 0, -4 n dt).
  const Eigen::Vector3d expected(1e-3 * n, 0., -4. * n * dt);
  EXPECT_LT((e.position.Get(0) - expected).norm(), 1e-15);
  // v = (d(n) - d(n-1)) / dt = (1e-3/dt, 0, -4).
  EXPECT_LT((e.velocity.Get(0) - Eigen::Vector3d(2., 0., -4.)).norm(), 1e-9);
  EXPECT_EQ(e.acceleration.Get(0), Eigen::Vector3d::Zero());
  // Elements without a condition stay where they are.
  EXPECT_EQ(e.position.Get(3), Eigen::Vector3d(3., 0., 0.));
}

TEST(PluginsApplyBoundaryCondition, RotationTurnsTheFaceRigidlyAboutItsCentroid) {
  DEM::DiscreteDomain d;
  const Eigen::Quaterniond q0(std::cos(0.2), 0., std::sin(0.2), 0.); // 0.4 rad about y
  d.AddSphere({2., 0., 0.}, 0.1, 1000.);
  d.AddSphere({2., 1., 0.}, 0.1, 1000., q0);
  d.AddSphere({2., 0., 2.}, 0.1, 1000.);
  DEM::ElementSet& face = d.CreateElementSet("Face");
  for (std::uint32_t i : {0u, 1u, 2u}) face.Add(i);
  const int n = 5;
  const double dt = 1e-3;
  Case run(d, General(n, dt) +
                  Phase("Processing", {"<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                                       "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                                       "<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
                  R"(
 <MathFunction Id="Twist"><Linear Slope="0.01"/></MathFunction>
 <BoundaryCondition Id="Turn" DiscreteElement3DSetId="Face">
   <Displacement>
     <Vector3D X="0.01" Y="0" Z="0"/>
     <Rotation3D X="Twist" Y="0" Z="0"/>
   </Displacement>
 </BoundaryCondition>)");
  const DEM::ElementArrays& e = run.Run().Domain().Elements();

  // By hand: theta = 0.05 rad about x, centroid c0 = (2, 1/3, 2/3), d = (0.01, 0, 0).
  const double theta = 0.01 * n, c = std::cos(theta), s = std::sin(theta);
  const double cy = 1. / 3., cz = 2. / 3.;
  const double initial[3][3] = {{2., 0., 0.}, {2., 1., 0.}, {2., 0., 2.}};
  for (int i = 0; i < 3; ++i) {
    const double y = initial[i][1] - cy, z = initial[i][2] - cz;
    const Eigen::Vector3d expected(2.01, cy + c * y - s * z, cz + s * y + c * z);
    EXPECT_LT((e.position.Get(i) - expected).norm(), 1e-14) << i;
    // Angular velocity: 0.01 rad per step about x.
    EXPECT_LT((e.angularVelocity.Get(i) - Eigen::Vector3d(0.01 / dt, 0., 0.)).norm(), 1e-8) << i;
  }
  // Orientation of element 1: (cos t/2, sin t/2 X) . (cos 0.2, sin 0.2 Y), expanded by hand.
  const double c1 = std::cos(theta / 2.), s1 = std::sin(theta / 2.);
  const double c2 = std::cos(0.2), s2 = std::sin(0.2);
  const Eigen::Quaterniond q = e.orientation.Get(1);
  EXPECT_NEAR(q.w(), c1 * c2, 1e-14);
  EXPECT_NEAR(q.x(), c2 * s1, 1e-14);
  EXPECT_NEAR(q.y(), c1 * s2, 1e-14);
  EXPECT_NEAR(q.z(), s1 * s2, 1e-14);
}

TEST(PluginsApplyBoundaryCondition, QuaternionIsNormalised) {
  DEM::DiscreteDomain d;
  d.AddSphere({1., 0., 0.}, 0.1, 1000.);
  d.AddSphere({-1., 0., 0.}, 0.1, 1000.);
  d.AddSphere({0., 3., 0.}, 0.1, 1000.);
  Case run(d, General(1, 1e-3) + Phase("Processing", {"<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
                  R"(
 <BoundaryCondition Id="Quarter" DiscreteElement3DSetId="Global">
   <Displacement>
     <Vector3D X="0" Y="0" Z="0"/>
     <Quaternion3D Qx="0" Qy="0" Qz="2" Qreal="2"/>
   </Displacement>
 </BoundaryCondition>)");
  const DEM::ElementArrays& e = run.Run().Domain().Elements();
  // 90 degrees about z about the centroid (0, 1, 0): (x, y) -> (-(y - 1), x + 1).
  const Eigen::Vector3d expected[3] = {{1., 2., 0.}, {1., 0., 0.}, {-2., 1., 0.}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((e.position.Get(i) - expected[i]).norm(), 1e-14) << i;
    EXPECT_NEAR(e.orientation.Get(i).w(), std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(e.orientation.Get(i).z(), std::sqrt(0.5), 1e-15);
  }
}

TEST(PluginsApplyBoundaryCondition, ReactionWorkEqualsTheSpringEnergyStored) {
  const int n = 50;
  Case run(Pair(),
           General(n, 1e-3) +
               Phase("PreProcessing", {"<PlugIn Id=\"ConvertBondToSpring\" Stiffness=\"1000\"/>"}) +
               Phase("Processing",
                     {"<PlugIn Id=\"ResetLoad\"/>",
                      "<PlugIn Id=\"ApplyBondLoad\" ComputeDeformationEnergy=\"yes\"/>",
                      "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                      "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                      "<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
               fixA + R"(
 <MathFunction Id="Ramp"><Linear Slope="1e-4"/></MathFunction>
 <BoundaryCondition Id="Pull" DiscreteElement3DSetId="B">
   <Displacement><Vector3D X="Ramp" Y="0" Z="0"/></Displacement>
 </BoundaryCondition>)");
  const DEM::DiscreteDomain& domain = run.Run().Domain();
  // Trapezoid of R = k u over u_0 .. u_{n-1} telescopes: W = 1/2 k u_{n-1}^2 exactly, the
  // strain energy of the last ApplyBondLoad (at u_{n-1}).
  const double u = 1e-4 * (n - 1);
  const double expected = 0.5 * 1000. * u * u;
  EXPECT_NEAR(domain.energy.externalWork, expected, 1e-9 * expected);
  EXPECT_NEAR(domain.energy.spring, expected, 1e-9 * expected);
}

TEST(PluginsApplyLocalDamping, SpringMassUnderConstantLoadConvergesToFOverK) {
  const auto finalStretch = [](const char* coefficient) {
    Case run(Pair(),
             General(3000, 0.) +
                 Phase("PreProcessing", {"<PlugIn Id=\"ConvertBondToSpring\" Stiffness=\"1e4\"/>",
                                         "<PlugIn Id=\"ComputeOptimalTimeStep\" Ratio=\"0.1\"/>"}) +
                 Phase("Processing",
                       {"<PlugIn Id=\"Check\"/>", "<PlugIn Id=\"ResetLoad\"/>",
                        "<PlugIn Id=\"ApplyLoad\"/>", "<PlugIn Id=\"ApplyBondLoad\"/>",
                        std::string("<PlugIn Id=\"ApplyLocalDamping\" Coefficient=\"") +
                            coefficient + "\"/>",
                        "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                        "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                        "<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
                 fixA + R"(
 <Load Id="Pull" DiscreteElement3DSetId="B">
   <TotalForce><Vector3D X="50" Y="0" Z="0"/></TotalForce>
 </Load>)");
    return run.Run().Domain().Elements().position.x[1] - 1.;
  };
  const double expected = 50. / 1e4; // x = F/k = 5 mm
  EXPECT_NEAR(finalStretch("0.7"), expected, 1e-6 * expected);
  // Without damping the mass still oscillates about F/k with amplitude F/k.
  EXPECT_GT(std::abs(finalStretch("0") - expected), 1e-2 * expected);
}

TEST(PluginsApplyLocalDamping, CoefficientMustLieInZeroOne) {
  Case run(Pair(), General(1, 1e-3) + Phase("Processing", {"<PlugIn Id=\"ApplyLocalDamping\" "
                                                          "Coefficient=\"1\"/>"}));
  const std::string error = run.Error();
  EXPECT_TRUE(Contains(error, "Coefficient")) << error;
  EXPECT_TRUE(Contains(error, "[0, 1)")) << error;
}

namespace {

// A 4-sphere beam chain (radius 0.5, spacing 1) with xMin = {0}, xMax = {3}.
DEM::DiscreteDomain BeamChain() {
  DEM::DiscreteDomain d;
  for (int i = 0; i < 4; ++i) d.AddSphere({double(i), 0., 0.}, 0.5, 1000.);
  for (std::uint32_t i = 0; i < 3; ++i) d.AddBond(i, i + 1);
  d.CreateElementSet("xMin").Add(0);
  d.CreateElementSet("xMax").Add(3);
  return d;
}

const char* const beams = "<PlugIn Id=\"ConvertBondToBeam\" YoungModulus=\"1e9\" "
                          "RadiusRatio=\"0.5\" PoissonRatio=\"0.3\"/>";

} // namespace

TEST(PluginsCheck, ANaNIsReportedWithElementAndIterationAndTheLastGoodStateIsSaved) {
  Case run(BeamChain(),
           General(100, 0.) +
               Phase("PreProcessing", {beams, "<PlugIn Id=\"ComputeOptimalTimeStep\"/>"}) +
               Phase("Processing", {"<PlugIn Id=\"Check3D\" SnapshotEvery=\"10\"/>",
                                    "<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyLoad\"/>",
                                    "<PlugIn Id=\"ApplyBondLoad\"/>",
                                    "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                                    "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                                    "<PlugIn Id=\"TestPluginsPoison\" At=\"37\" Element=\"2\"/>"}) +
               R"(
 <Load Id="Pull" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="1e3" Y="0" Z="0"/></TotalForce>
 </Load>)");
  const std::string error = run.Error();
  EXPECT_TRUE(Contains(error, "element 2: velocity is NaN at iteration 38 (t = ")) << error;
  // dt = 0.14 sqrt(M/K): the hint does not blame the time step.
  EXPECT_TRUE(Contains(error, "x min sqrt(M/K)")) << error;
  EXPECT_TRUE(Contains(error, "x the stability limit 2/omega_max = ")) << error;
  EXPECT_TRUE(Contains(error, "is below the stability limit")) << error;
  const std::string saved = run.OutDir() + "/LastGood_00000030.gdd";
  EXPECT_TRUE(Contains(error, saved)) << error;
  ASSERT_TRUE(std::filesystem::exists(saved));
  const DEM::DiscreteDomain good = DEM::DomainFile::Load(saved);
  EXPECT_EQ(good.iteration, 30);
  EXPECT_EQ(good.ElementCount(), 4u);
  for (double v : good.Elements().velocity.x) EXPECT_TRUE(std::isfinite(v));
}

TEST(PluginsCheck, ATimeStepFarAboveTheCriticalStepIsCaught) {
  // sqrt(M/K) is about 1e-3 s here; dt = 0.05 s diverges within a few steps.
  Case run(BeamChain(),
           General(1000, 0.05) + Phase("PreProcessing", {beams}) +
               Phase("Processing", {"<PlugIn Id=\"Check\"/>", "<PlugIn Id=\"ResetLoad\"/>",
                                    "<PlugIn Id=\"ApplyLoad\"/>", "<PlugIn Id=\"ApplyBondLoad\"/>",
                                    "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                                    "<PlugIn Id=\"IntegrateAccelerationAngular\"/>"}) +
               R"(
 <Load Id="Pull" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="1e3" Y="0" Z="0"/></TotalForce>
 </Load>)");
  const std::string error = run.Error();
  EXPECT_TRUE(Contains(error, "plugin 'Check' failed at iteration")) << error;
  EXPECT_TRUE(Contains(error, "time step is probably above the critical step: lower "
                              "ComputeOptimalTimeStep Ratio, currently dt = 0.05 s")) << error;
  // It names the runaway element (the first found in index order) and what it did.
  EXPECT_TRUE(std::regex_search(error, std::regex("element [0-9]+: moved [0-9.]+ of its radius"))) << error;
  EXPECT_TRUE(Contains(error, "LastGood_00000000.gdd")) << error;
}

TEST(PluginsCheck, AStableRunPasses) {
  Case run(BeamChain(),
           General(300, 0.) +
               Phase("PreProcessing", {beams, "<PlugIn Id=\"ComputeOptimalTimeStep\"/>"}) +
               Phase("Processing", {"<PlugIn Id=\"Check\"/>", "<PlugIn Id=\"ResetLoad\"/>",
                                    "<PlugIn Id=\"ApplyLoad\"/>", "<PlugIn Id=\"ApplyBondLoad\"/>",
                                    "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                                    "<PlugIn Id=\"IntegrateAccelerationAngular\"/>"}) +
               R"(
 <Load Id="Pull" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="1e3" Y="0" Z="0"/></TotalForce>
 </Load>)");
  EXPECT_EQ(run.Error(), "<no error>");
}

namespace {

// Two unbonded spheres of radius 0.5 whose centres are 0.99 apart: overlap 0.01.
DEM::DiscreteDomain Touching() {
  DEM::DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 0.5, 1000.);
  d.AddSphere({0.99, 0., 0.}, 0.5, 1000.);
  return d;
}

std::string ContactRun(const std::string& attributes) {
  return General(1, 1e-6) + Phase("Processing", {"<PlugIn Id=\"ResetLoad\"/>",
                                                 "<PlugIn Id=\"ApplyContactLoad\" " + attributes +
                                                     "/>"});
}

} // namespace

TEST(PluginsApplyContactLoad, TheLawNamedTakesItsOwnAttributes) {
  Case linear(Touching(), ContactRun("Law=\"LinearSpring\" Stiffness=\"2e3\""));
  const DEM::ContactArrays& c = linear.Run().Domain().Contacts();
  ASSERT_EQ(c.Size(), 1u);
  EXPECT_NEAR(c.normalForce[0], 2e3 * 0.01, 1e-9); // k delta
  // Hertz, one material: E* = E / (2 (1 - nu^2)), R* = 0.25; F = 4/3 E* sqrt(R*) delta^1.5.
  Case hertz(Touching(), ContactRun("Law=\"Hertz\" YoungModulus=\"1e6\" PoissonRatio=\"0.2\""));
  const double eStar = 1e6 / (2. * (1. - 0.04));
  const double force = 4. / 3. * eStar * 0.5 * std::pow(0.01, 1.5);
  EXPECT_NEAR(hertz.Run().Domain().Contacts().normalForce[0], force, 1e-12 * force);
}

TEST(PluginsApplyContactLoad, UnknownLawsAndAttributesAreRejectedWithSuggestions) {
  const std::string misspelt =
      Case(Touching(), ContactRun("Law=\"LinearSpring\" Stifness=\"2e3\"")).Error();
  EXPECT_TRUE(Contains(misspelt, "Stifness")) << misspelt;
  EXPECT_TRUE(Contains(misspelt, "Stiffness")) << misspelt;
  const std::string foreign =
      Case(Touching(), ContactRun("Law=\"LinearSpring\" Stiffness=\"1\" YoungModulus=\"1e9\""))
          .Error();
  EXPECT_TRUE(Contains(foreign, "YoungModulus")) << foreign;
  const std::string unknown = Case(Touching(), ContactRun("Law=\"Hurtz\"")).Error();
  EXPECT_TRUE(Contains(unknown, "Hurtz")) << unknown;
  EXPECT_TRUE(Contains(unknown, "Hertz")) << unknown;
  const std::string missing = Case(Touching(), ContactRun("Law=\"Hertz\"")).Error();
  EXPECT_TRUE(Contains(missing, "YoungModulus")) << missing;
  EXPECT_TRUE(Contains(missing, "has no material")) << missing;
  EXPECT_TRUE(Contains(missing, "SetMaterial")) << missing;
  const std::string bad =
      Case(Touching(), ContactRun("Law=\"Hertz\" YoungModulus=\"1e9\" PoissonRatio=\"0.7\""))
          .Error();
  EXPECT_TRUE(Contains(bad, "case.inp:")) << bad;
  EXPECT_TRUE(Contains(bad, "(-1, 0.5]")) << bad;
}

namespace {

// Three spheres of radius 0.5 in a row, 0.99 apart (overlap 0.01), in sets Left, Middle, Right,
// resting on a plane y = -0.49 that CreatePlane adds (overlap 0.01 each).
DEM::DiscreteDomain ThreeInARow() {
  DEM::DiscreteDomain d;
  for (int i = 0; i < 3; ++i) d.AddSphere({0.99 * i, 0., 0.}, 0.5, 1000.);
  d.CreateElementSet("Left").Add(0);
  d.CreateElementSet("Middle").Add(1);
  d.CreateElementSet("Right").Add(2);
  return d;
}

std::string TableRun(const std::string& rows, const std::string& attributes = "") {
  return General(1, 1e-6) +
         Phase("PreProcessing",
               {"<PlugIn Id=\"CreatePlane\" Set=\"Tool\" PointY=\"-0.49\"/>",
                "<PlugIn Id=\"SetMaterial\" Name=\"Glass\" YoungModulus=\"7e6\" "
                "PoissonRatio=\"0.22\" Density=\"2500\"/>",
                "<PlugIn Id=\"SetMaterial\" Set=\"Tool\" Name=\"Steel\" YoungModulus=\"2.1e7\" "
                "PoissonRatio=\"0.3\" Density=\"7800\"/>"}) +
         Phase("Processing", {"<PlugIn Id=\"ResetLoad\"/>",
                              "<PlugIn Id=\"ApplyContactLoad\" DampingRatio=\"0.1\"" +
                                  attributes + ">" + rows +
                                  "</PlugIn>"});
}

} // namespace

TEST(PluginsApplyContactLoad, PairRowsChooseEachPairsLawWithTheMaterials) {
  // Table 4.2 in small: sphere/plane Hertz with the two materials, Left/Middle a spring,
  // Middle/Right nothing.
  Case table(ThreeInARow(),
             TableRun("<Pair First=\"Tool\" Second=\"Global\" Law=\"Hertz\" DampingRatio=\"0\"/>"
                      "<Pair First=\"Left\" Second=\"Middle\" Law=\"LinearSpring\" "
                      "Stiffness=\"2e3\"/>"
                      "<Pair First=\"Middle\" Second=\"Right\" Law=\"None\"/>"));
  const DEM::DiscreteDomain& d = table.Run().Domain();
  const DEM::ContactArrays& c = d.Contacts();
  ASSERT_EQ(c.Size(), 4u); // Left/Middle, then the three on the plane
  const double eStar = DEM::ContactLaw::EffectiveModulus(7e6, 0.22, 2.1e7, 0.3);
  const double hertz = 4. / 3. * eStar * std::sqrt(0.5) * std::pow(0.01, 1.5); // R* = R
  EXPECT_NEAR(c.normalForce[0], 2e3 * 0.01, 1e-9);
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_TRUE(d.Elements().IsPlane(c.first[k]));
    EXPECT_NEAR(c.normalForce[k], hertz, 1e-12 * hertz);
    EXPECT_EQ(c.damping[k], 0.); // the row's own DampingRatio
  }
  EXPECT_GT(c.damping[0], 0.); // the plugin's DampingRatio
  EXPECT_EQ(d.Elements().mass[2], 2500. * 4. / 3. * M_PI * 0.125); // Glass's density
}

TEST(PluginsApplyContactLoad, BadPairRowsAreRejectedAtTheirLine) {
  const std::string noLaw = Case(ThreeInARow(), TableRun("<Pair First=\"Left\" Second=\"Tool\"/>"))
                                .Error();
  EXPECT_TRUE(Contains(noLaw, "needs Law")) << noLaw;
  const std::string foreign =
      Case(ThreeInARow(), TableRun("<Pair First=\"Left\" Second=\"Tool\" Law=\"None\" "
                                   "Stiffness=\"1\"/>"))
          .Error();
  EXPECT_TRUE(Contains(foreign, "Stiffness")) << foreign;
  const std::string set =
      Case(ThreeInARow(), TableRun("<Pair First=\"Lft\" Second=\"Tool\" Law=\"Hertz\"/>")).Error();
  EXPECT_TRUE(Contains(set, "'Lft'")) << set;
  EXPECT_TRUE(Contains(set, "Left")) << set;
  const std::string child =
      Case(ThreeInARow(), TableRun("<Pairs First=\"Left\" Second=\"Tool\" Law=\"Hertz\"/>"))
          .Error();
  EXPECT_TRUE(Contains(child, "Pairs")) << child;
  // With rows and no Law attribute, the plugin has no law attributes of its own.
  const std::string stray =
      Case(ThreeInARow(), TableRun("<Pair First=\"Left\" Second=\"Tool\" Law=\"None\"/>",
                                   " YoungModulus=\"1e9\""))
          .Error();
  EXPECT_TRUE(Contains(stray, "YoungModulus")) << stray;
  const std::string friction =
      Case(ThreeInARow(), TableRun("<Pair First=\"Left\" Second=\"Tool\" Law=\"None\" "
                                   "Friction=\"-0.2\"/>"))
          .Error();
  EXPECT_TRUE(Contains(friction, "Friction must be 0 or positive")) << friction;
}

TEST(PluginsDetectWear, EveryClusterButTheBlockIsWear) {
  // A chain of six bonded spheres in set Block plus one unbonded sphere outside it; bond 1 is
  // broken: {0, 1} and {2..5} (the block). The outside sphere is not searched.
  DEM::DiscreteDomain d;
  for (int i = 0; i < 7; ++i) d.AddSphere({2. * i, 0., 0.}, 0.5, 1000.);
  for (int i = 0; i < 5; ++i) d.AddBond(i, i + 1);
  DEM::ElementSet& block = d.CreateElementSet("Block");
  for (int i = 0; i < 6; ++i) block.Add(i);
  d.Break(1);
  Case wear(d, General(1, 1e-6) +
                   Phase("Processing", {"<PlugIn Id=\"DetectWear\" Among=\"Block\"/>"}));
  DEM::ComputeProblem& problem = wear.Run();
  EXPECT_EQ(problem.Domain().GetElementSet("Wear").Items(), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(problem.Results().at("wear_elements"), "2");
  EXPECT_EQ(problem.Results().at("wear_clusters"), "1");
  Case withBlock(d, General(1, 1e-6) + Phase("Processing", {"<PlugIn Id=\"DetectWear\" "
                                                            "Among=\"Block\" Block=\"Part\"/>"}));
  EXPECT_EQ(withBlock.Run().Domain().GetElementSet("Part").Items(),
            (std::vector<std::uint32_t>{2, 3, 4, 5}));
  const std::string same =
      Case(d, General(1, 1e-6) + Phase("Processing", {"<PlugIn Id=\"DetectWear\" "
                                                      "Among=\"Block\" Set=\"Block\"/>"}))
          .Error();
  EXPECT_TRUE(Contains(same, "cannot be the set searched")) << same;
}

TEST(PluginsDetectSurface, TheLowestLayerFacingTheToolAndItsSensors) {
  // Two layers of 3 x 3 unit spheres (y = 0 and y = 2) with one sphere missing from the lower
  // layer: seen along -y, the surface is the 8 lower spheres and the upper one above the hole.
  // The sensors read the set DetectSurface fills after their Init: its size (9), its mean
  // height ((8 x 0 + 2) / 9) and the contacts with an element in it (none: the spheres are
  // 2 radii apart and bonded, so the ContactForce sensor counts 0).
  DEM::DiscreteDomain d;
  std::uint32_t above = 0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        if (j == 0 && i == 1 && k == 1) continue; // the hole
        const std::uint32_t e = d.AddSphere({2. * i, 2. * j, 2. * k}, 1., 1000.);
        if (j == 1 && i == 1 && k == 1) above = e;
      }
  Case surface(d, General(1, 1e-6) +
                      Phase("Processing",
                            {"<PlugIn Id=\"DetectSurface\" Spacing=\"0.6\"/>",
                             "<PlugIn Id=\"WriteSensors\"><Sensor Type=\"SetSize\" "
                             "Set=\"AbradedSurface\" Id=\"S\"/><Sensor Type=\"MeanPosition\" "
                             "Set=\"AbradedSurface\" Id=\"S\"/><Sensor Type=\"ContactForce\" "
                             "Set=\"Global\"/></PlugIn>"}));
  DEM::ComputeProblem& problem = surface.Run();
  const std::vector<std::uint32_t> found = problem.Domain().GetElementSet("AbradedSurface").Items();
  ASSERT_EQ(found.size(), 9u);
  EXPECT_TRUE(std::binary_search(found.begin(), found.end(), above));
  EXPECT_EQ(problem.Results().at("surface_elements"), "9");
  const std::vector<std::string> lines = Lines(ReadText(surface.OutDir() + "/Sensors.txt"));
  ASSERT_EQ(lines.size(), 2u);
  const std::vector<std::string> header = Fields(lines[0]), row = Fields(lines[1]);
  ASSERT_EQ(header.size(), row.size());
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return std::stod(row[at - header.begin()]);
  };
  EXPECT_EQ(column("S_Elements[-]"), 9.);
  EXPECT_NEAR(column("S_PositionY[m]"), 2. / 9., 1e-15);
  EXPECT_NEAR(column("S_PositionX[m]"), 2., 1e-15);
  EXPECT_EQ(column("Global_Contacts[-]"), 0.);
  const std::string along =
      Case(d, General(1, 1e-6) + Phase("Processing", {"<PlugIn Id=\"DetectSurface\" "
                                                      "DirectionY=\"0\"/>"}))
          .Error();
  EXPECT_TRUE(Contains(along, "the direction is zero")) << along;
}

TEST(PluginsWriteSensors, ContactForceSumsTheNormalForcesOfASetsContacts) {
  // Three unit spheres along x overlapping by 0.01 and 0.02, a linear spring k = 1000 N/m:
  // contact forces 10 N and 20 N. Set A = {0}: one contact of 10 N; Global: 30 N, largest 20 N.
  DEM::DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 1., 1000.);
  d.AddSphere({1.99, 0., 0.}, 1., 1000.);
  d.AddSphere({3.97, 0., 0.}, 1., 1000.);
  d.CreateElementSet("A").Add(0);
  Case contacts(d, General(1, 1e-6) +
                       Phase("Processing",
                             {"<PlugIn Id=\"ResetLoad\"/>",
                              "<PlugIn Id=\"ApplyContactLoad\" Law=\"LinearSpring\" "
                              "Stiffness=\"1000\"/>",
                              "<PlugIn Id=\"WriteSensors\"><Sensor Type=\"ContactForce\" "
                              "Set=\"A\"/><Sensor Type=\"ContactForce\" Set=\"Global\"/>"
                              "</PlugIn>"}));
  contacts.Run();
  const std::vector<std::string> lines = Lines(ReadText(contacts.OutDir() + "/Sensors.txt"));
  ASSERT_EQ(lines.size(), 2u);
  const std::vector<std::string> row = Fields(lines[1]);
  ASSERT_EQ(row.size(), 8u); // iteration, time, 3 + 3 columns
  EXPECT_NEAR(std::stod(row[2]), 10., 1e-9);
  EXPECT_NEAR(std::stod(row[3]), 10., 1e-9);
  EXPECT_EQ(std::stod(row[4]), 1.);
  EXPECT_NEAR(std::stod(row[5]), 30., 1e-9);
  EXPECT_NEAR(std::stod(row[6]), 20., 1e-9);
  EXPECT_EQ(std::stod(row[7]), 2.);
}

TEST(PluginsWriteBrokenBonds, EveryBrokenBondOnceWithItsRupture) {
  // A chain of four unit spheres tied by beams, one bond broken before the run; the first
  // element clamped and a force on the last one above the beams' strength: the beams break
  // during the run. Every broken bond appears once, with the iteration, time and position the
  // domain recorded at its rupture (mid-point of its elements, x between theirs).
  DEM::DiscreteDomain d;
  for (int i = 0; i < 4; ++i) d.AddSphere({2. * i, 0., 0.}, 1., 1000.);
  for (std::uint32_t i = 0; i < 3; ++i) d.AddBond(i, i + 1);
  d.Break(2);
  d.CreateElementSet("xMin").Add(0);
  d.CreateElementSet("xMax").Add(2);
  Case run(d, General(400, 2e-3) + // stable step ~0.1 sqrt(m/k) = 3e-3 s
                  Phase("PreProcessing",
                        {"<PlugIn Id=\"ConvertBondToBeam\" Bond3DSet=\"Global\" "
                         "YoungModulus=\"1e7\" RadiusRatio=\"0.5\" PoissonRatio=\"0.3\" "
                         "FailureStress=\"1e4\"/>"}) +
                  Phase("Processing",
                        {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyLoad\"/>",
                         "<PlugIn Id=\"ApplyBondLoad\"/>", "<PlugIn Id=\"WriteBrokenBonds\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                         "<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
                  R"(
 <Load Id="Pull" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X="1e4" Y="0." Z="0."/></TotalForce>
 </Load>
 <BoundaryCondition Id="Fix" DiscreteElement3DSetId="xMin">
   <Displacement><Vector3D X="0." Y="0." Z="0."/></Displacement>
 </BoundaryCondition>)");
  const DEM::DiscreteDomain& end = run.Run().Domain();
  const DEM::BondArrays& b = end.Bonds();
  ASSERT_GE(end.BrokenBondCount(), 2u); // the pre-broken one and at least one more
  const std::vector<std::string> lines = Lines(ReadText(run.OutDir() + "/BrokenBonds.txt"));
  ASSERT_EQ(lines.size(), 1 + end.BrokenBondCount());
  EXPECT_EQ(Fields(lines[0])[0], "Iteration[-]");
  EXPECT_EQ(Fields(lines[1])[2], "2"); // logged at the first call
  std::set<std::size_t> seen;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string> f = Fields(lines[l]);
    ASSERT_EQ(f.size(), 8u);
    const std::size_t k = std::stoul(f[2]);
    EXPECT_TRUE(seen.insert(k).second) << "bond " << k << " twice";
    ASSERT_TRUE(b.broken[k]);
    EXPECT_EQ(std::stoll(f[0]), b.brokenIteration[k]);
    EXPECT_EQ(std::stod(f[1]), b.brokenTime[k]);
    EXPECT_EQ(std::stoul(f[3]), b.first[k]);
    const double x = std::stod(f[5]);
    EXPECT_EQ(x, b.brokenPosition.x[k]);
    EXPECT_GT(x, 2. * b.first[k]);
    if (l > 1) {
      EXPECT_GT(std::stoll(f[0]), 0); // broke during the run
    }
  }
}

namespace {

// A tool plane (normal +y, moving along x at 0.24 m/s, the thesis's reference speed) and one
// abrasive above it pushed by a constant force (0, 5, 2) N, driven `mode` for 100 steps of 1 ms.
DEM::DiscreteDomain DrivenAbrasive(const std::string& mode) {
  DEM::DiscreteDomain d;
  d.CreateElementSet("Tool").Add(d.AddPlane({0., 0., 0.}, {0., 1., 0.}));
  d.CreateElementSet("Abrasive").Add(d.AddSphere({1., 2., 3.}, 1., 1000.));
  Case run(d, General(100, 1e-3) +
                  Phase("PreProcessing", {"<PlugIn Id=\"SetVelocity\" Set=\"Tool\" "
                                          "VelocityX=\"0.24\"/>"}) +
                  Phase("Processing",
                        {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyLoad\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                         "<PlugIn Id=\"DriveAbrasives\" Set=\"Abrasive\" Tool=\"Tool\" Mode=\"" +
                             mode + "\"/>"}) +
                  R"(
 <Load Id="Push" DiscreteElement3DSetId="Abrasive">
   <TotalForce><Vector3D X="0." Y="5." Z="2."/></TotalForce>
 </Load>)");
  return run.Run().Domain();
}

} // namespace

TEST(PluginsDriveAbrasives, SemiFreeFollowsTheToolHoldsItsHeightAndIsFreeAcross) {
  // Velocity Verlet is exact for a constant force: a free component moves by F t^2 / (2 m).
  const double t = 0.1, m = 1000. * 4. / 3. * M_PI, tool = 0.24 * t;
  const DEM::DiscreteDomain semi = DrivenAbrasive("SemiFree");
  const Eigen::Vector3d p = semi.Elements().position.Get(1);
  EXPECT_NEAR(semi.Elements().position.x[0], tool, 1e-15);
  EXPECT_NEAR(p.x(), 1. + tool, 1e-14);                       // with the tool
  EXPECT_EQ(p.y(), 2.);                                        // held, whatever the load
  EXPECT_NEAR(p.z() - 3., 2. * t * t / (2. * m), 1e-9 * 2. * t * t / (2. * m)); // free
  EXPECT_NEAR(semi.Elements().velocity.x[1], 0.24, 1e-15);
  EXPECT_EQ(semi.Elements().velocity.y[1], 0.);
  const DEM::DiscreteDomain bound = DrivenAbrasive("Bound");
  EXPECT_NEAR((bound.Elements().position.Get(1) - Eigen::Vector3d(1. + tool, 2., 3.)).norm(), 0.,
              1e-14);
  const DEM::DiscreteDomain loose = DrivenAbrasive("Free");
  EXPECT_NEAR(loose.Elements().position.x[1], 1., 1e-15); // nothing drags it
  EXPECT_NEAR(loose.Elements().position.y[1] - 2., 5. * t * t / (2. * m), 1e-9);
}

namespace {

// A wall element of mass M on a linear spring k (a bonded sphere held in place below it), pushed
// down by a preload F along -y, for `steps` steps; returns the wall's displacement history.
std::vector<double> WallOnSpring(const std::string& mode, double preload, long steps, double dt) {
  DEM::DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 1., 1000.);
  d.AddSphere({0., 2., 0.}, 1., 1000.);
  d.AddBond(0, 1);
  d.CreateElementSet("Base").Add(0);
  d.CreateElementSet("Top").Add(1);
  Case run(d, General(steps, dt) +
                  Phase("PreProcessing", {"<PlugIn Id=\"ConvertBondToSpring\" "
                                          "Bond3DSet=\"Global\" Stiffness=\"1e6\"/>"}) +
                  Phase("Processing",
                        {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyBondLoad\"/>",
                         "<PlugIn Id=\"WriteSensors\"><Sensor Type=\"MeanDisplacement\" "
                         "Set=\"Top\"/></PlugIn>",
                         "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                         "<PlugIn Id=\"ApplyTopWall\" Set=\"Top\" Mode=\"" + mode +
                             "\" Preload=\"" + std::to_string(preload) + "\"/>",
                         "<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
                  R"(
 <BoundaryCondition Id="Fix" DiscreteElement3DSetId="Base">
   <Displacement><Vector3D X="0." Y="0." Z="0."/></Displacement>
 </BoundaryCondition>)");
  run.Run();
  std::vector<double> y;
  const std::vector<std::string> lines = Lines(ReadText(run.OutDir() + "/Sensors.txt"));
  for (std::size_t l = 1; l < lines.size(); ++l) y.push_back(std::stod(Fields(lines[l])[3]));
  return y;
}

} // namespace

TEST(PluginsApplyTopWall, PerElementWallLetsEachElementStopAtItsOwnCompression) {
  // Two wall elements, each on its own spring to a held base (k and 4k), the preload F shared
  // (F/2 each, eq 4.14): alone, element i descends to -2 (F/2) / k_i and stays; as one rigid
  // body they descend together to -2F / (k + 4k). 2000 steps of 0.5 ms (period 0.407 s for k).
  const double F = 1e3, k = 1e6;
  const auto run = [&](const std::string& rigid) {
    DEM::DiscreteDomain d;
    for (int c = 0; c < 2; ++c) {
      d.AddSphere({10. * c, 0., 0.}, 1., 1000.);
      d.AddSphere({10. * c, 2., 0.}, 1., 1000.);
      d.AddBond(2 * c, 2 * c + 1);
    }
    d.MakeSpring(0, k);
    d.MakeSpring(1, 4. * k);
    d.CreateElementSet("Base").Add(0);
    d.ElementSetRef("Base").Add(2);
    d.CreateElementSet("Top").Add(1);
    d.ElementSetRef("Top").Add(3);
    Case c(d, General(2000, 5e-4) +
                  Phase("Processing",
                        {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyBondLoad\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                         "<PlugIn Id=\"ApplyTopWall\" Set=\"Top\" Preload=\"1000\" Rigid=\"" +
                             rigid + "\"/>",
                         "<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
                  R"(
 <BoundaryCondition Id="Fix" DiscreteElement3DSetId="Base">
   <Displacement><Vector3D X="0." Y="0." Z="0."/></Displacement>
 </BoundaryCondition>)");
    const DEM::ElementArrays& e = c.Run().Domain().Elements();
    return std::pair{e.position.y[1] - 2., e.position.y[3] - 2.};
  };
  const auto [soft, stiff] = run("no");
  EXPECT_NEAR(soft, -F / k, 1e-4 * F / k);
  EXPECT_NEAR(stiff, -F / (4. * k), 1e-4 * F / k);
  const auto [a, b] = run("yes");
  EXPECT_NEAR(a, -2. * F / (5. * k), 1e-4 * F / k);
  EXPECT_EQ(a, b);
}

TEST(PluginsApplyTopWall, UnidirectionalWallStopsAtTheLargestCompression) {
  // m x'' = -F - k x from rest: x oscillates between 0 and -2F/k (period 2 pi sqrt(m/k)). The
  // constant-force wall does; the unidirectional one descends to -2F/k, where the spring pushes
  // back with 2F > F, and stays there. m = 4188.8 kg, k = 1e6 N/m: period 0.407 s; 2000 steps of
  // 0.5 ms cover 2.5 periods. Tolerances: the step's discretisation, (dt / period)^2 ~ 2e-6,
  // and the 0.5 ms sampling of the turning point (1e-4 of the amplitude).
  const double F = 1e3, k = 1e6, bottom = -2. * F / k;
  const std::vector<double> both = WallOnSpring("ConstantForce", F, 2000, 5e-4);
  const std::vector<double> down = WallOnSpring("Unidirectional", F, 2000, 5e-4);
  ASSERT_EQ(both.size(), 2000u);
  EXPECT_NEAR(*std::min_element(both.begin(), both.end()), bottom, 1e-4 * -bottom);
  EXPECT_NEAR(*std::max_element(both.begin() + 1000, both.end()), 0., 1e-4 * -bottom); // back up
  EXPECT_NEAR(down.back(), bottom, 1e-4 * -bottom);
  for (std::size_t s = 1; s < down.size(); ++s) EXPECT_LE(down[s], down[s - 1]) << s; // never up
  // Eq 4.16 with the thesis's reference (Table 4.4): M_pr = 1.6 kg on a sample of radius
  // R_s = 25.2 mm gives p = M g / (pi R_s^2) = 7.86 kPa, F_pr = p L_X L_Z = 1.8e-4 N on the
  // 150 um block (thesis: 1.8e-4 N).
  DEM::DiscreteDomain block;
  DEM::PeriodicBox box;
  box.periodic = {true, false, true};
  box.length = Eigen::Vector3d(150e-6, 0., 150e-6);
  block.SetPeriodicity(box);
  block.CreateElementSet("Top").Add(block.AddSphere({0., 0., 0.}, 5e-6, 2201.));
  Case weighted(block, General(1, 1e-10) +
                           Phase("Processing", {"<PlugIn Id=\"ApplyTopWall\" Set=\"Top\" "
                                                "PreloadMass=\"1.6\" SampleRadius=\"0.0252\"/>"}));
  const double preload = std::stod(weighted.Run().Results().at("top_wall_preload"));
  EXPECT_NEAR(preload, 1.6 * 9.81 * 150e-6 * 150e-6 / (M_PI * 0.0252 * 0.0252), 1e-18);
  EXPECT_NEAR(preload, 1.8e-4, 0.05e-4);
}

TEST(PluginsSaveOnEvent, SnapshotsExactlyWhenABondNearsItsStrengthSpacedOut) {
  // One beam, its first sphere clamped, a suddenly applied force of 48 % of its strength on the
  // other: undamped, the stress ratio oscillates between 0 and 0.96 (twice the static 0.48,
  // period 0.21 s = 104 steps), above the threshold 0.9 for a few steps each period. The
  // snapshots must be those the rule gives from the ratio sensor of every step: ratio >= 0.9
  // and at least MinSpacing = 30 iterations since the last one.
  DEM::DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 1., 1000.);
  d.AddSphere({2., 0., 0.}, 1., 1000.);
  d.AddBond(0, 1);
  d.CreateElementSet("xMin").Add(0);
  d.CreateElementSet("xMax").Add(1);
  const double force = 0.48 * M_PI * 0.25 * 1e4; // 0.48 x area x failure stress
  Case run(d, General(500, 2e-3) +
                  Phase("PreProcessing",
                        {"<PlugIn Id=\"ConvertBondToBeam\" Bond3DSet=\"Global\" "
                         "YoungModulus=\"1e7\" RadiusRatio=\"0.5\" PoissonRatio=\"0.3\" "
                         "FailureStress=\"1e4\"/>"}) +
                  Phase("Processing",
                        {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyLoad\"/>",
                         "<PlugIn Id=\"ApplyBondLoad\"/>",
                         "<PlugIn Id=\"WriteSensors\"><Sensor Type=\"LargestStressRatio\"/>"
                         "</PlugIn>",
                         "<PlugIn Id=\"SaveOnEvent\" MinSpacing=\"30\" Format=\"gdd\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                         "<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
                  R"(
 <Load Id="Pull" DiscreteElement3DSetId="xMax">
   <TotalForce><Vector3D X=")" + std::to_string(force) + R"(" Y="0." Z="0."/></TotalForce>
 </Load>
 <BoundaryCondition Id="Fix" DiscreteElement3DSetId="xMin">
   <Displacement><Vector3D X="0." Y="0." Z="0."/></Displacement>
 </BoundaryCondition>)");
  run.Run();
  const std::vector<std::string> rows = Lines(ReadText(run.OutDir() + "/Sensors.txt"));
  std::vector<long> expected;
  double peak = 0.;
  for (std::size_t l = 1; l < rows.size(); ++l) {
    const std::vector<std::string> f = Fields(rows[l]);
    const long iteration = std::stol(f[0]);
    const double ratio = std::stod(f[2]);
    peak = std::max(peak, ratio);
    if (ratio >= 0.9 && (expected.empty() || iteration - expected.back() >= 30))
      expected.push_back(iteration);
  }
  EXPECT_NEAR(peak, 0.96, 0.01); // the dynamic overshoot of a step load
  ASSERT_GE(expected.size(), 4u);
  std::vector<long> written;
  const std::vector<std::string> log = Lines(ReadText(run.OutDir() + "/Event.txt"));
  for (std::size_t l = 1; l < log.size(); ++l) written.push_back(std::stol(Fields(log[l])[0]));
  EXPECT_EQ(written, expected);
  for (const long iteration : written) {
    char name[32];
    std::snprintf(name, sizeof name, "/Event_%08ld.gdd", iteration);
    EXPECT_TRUE(std::filesystem::exists(run.OutDir() + name)) << name;
  }
}

TEST(PluginsDetectWear, WearLeavingThePeriodicCellIsRemovedAndThePluginsFollow) {
  // Cell periodic along x, L = 40 mm. A bonded pair of wear (elements 0, 1, not tied to the
  // block: a 5-sphere chain, elements 2-6) moves at 1 m/s towards x = L; each element is
  // removed once its own centre crosses the face: element 0 after 1.55 mm (155 steps of
  // 10 us), element 1 after 3.55 mm (355 steps). The plugins that keep indices follow the
  // renumbering: the boundary condition still holds element 6 (then 4) at its place, and the
  // sensor of element 7 (then 5), moving at 1 m/s along y, sees no jump.
  const double R = 1e-3, v = 1.;
  DEM::DiscreteDomain d;
  DEM::PeriodicBox box;
  box.periodic = {true, false, false};
  box.length = Eigen::Vector3d(40 * R, 0., 0.);
  d.SetPeriodicity(box);
  d.AddSphere({40 * R - 1.55 * R, 0., 0.}, R, 1000.);
  d.AddSphere({40 * R - 3.55 * R, 0., 0.}, R, 1000.);
  for (int i = 0; i < 5; ++i) d.AddSphere({(10. + 2. * i) * R, 0., 0.}, R, 1000.);
  d.AddSphere({25 * R, 5 * R, 0.}, R, 1000.);
  d.AddBond(0, 1);
  for (std::uint32_t i = 2; i < 6; ++i) d.AddBond(i, i + 1);
  DEM::ElementSet& block = d.CreateElementSet("Block");
  for (std::uint32_t i = 0; i < 7; ++i) block.Add(i);
  d.CreateElementSet("Fixed").Add(6);
  d.CreateElementSet("Mover").Add(7);
  d.Elements().velocity.Set(0, {v, 0., 0.});
  d.Elements().velocity.Set(1, {v, 0., 0.});
  d.Elements().velocity.Set(7, {0., v, 0.});
  d.Break(3); // a broken bond in the chain (the block stays the largest cluster) starts DetectWear
  Case run(d, General(500, 1e-5) +
                  Phase("PreProcessing", {"<PlugIn Id=\"ConvertBondToSpring\" "
                                          "Bond3DSet=\"Global\" Stiffness=\"1e3\"/>"}) +
                  Phase("Processing",
                        {"<PlugIn Id=\"ResetLoad\"/>", "<PlugIn Id=\"ApplyBondLoad\"/>",
                         "<PlugIn Id=\"DetectWear\" Among=\"Block\" Remove=\"yes\"/>",
                         "<PlugIn Id=\"WriteSensors\"><Sensor Type=\"MeanDisplacement\" "
                         "Set=\"Mover\"/><Sensor Type=\"SetSize\" Set=\"Global\"/></PlugIn>",
                         "<PlugIn Id=\"IntegrateAccelerationLinear\"/>",
                         "<PlugIn Id=\"IntegrateAccelerationAngular\"/>",
                         "<PlugIn Id=\"ApplyBoundaryCondition\"/>"}) +
                  Phase("PostProcessing", {"<PlugIn Id=\"SaveHDF5\" File=\"End.h5\"/>"}) +
                  R"(
 <BoundaryCondition Id="Hold" DiscreteElement3DSetId="Fixed">
   <Displacement><Vector3D X="0." Y="0." Z="0."/></Displacement>
 </BoundaryCondition>)");
  DEM::ComputeProblem& problem = run.Run();
  const DEM::DiscreteDomain& end = problem.Domain();
  ASSERT_EQ(end.ElementCount(), 6u);
  // SaveHDF5 in PostProcessing had written no frame when the elements went: it follows, and
  // its frame is in the file (renamed from .part when the run finishes).
  EXPECT_TRUE(std::filesystem::exists(run.OutDir() + "/End.h5"));
  EXPECT_EQ(problem.Results().at("wear_removed"), "2");
  EXPECT_EQ(end.GetElementSet("Fixed").Items(), (std::vector<std::uint32_t>{4}));
  EXPECT_EQ(end.Elements().position.Get(4), Eigen::Vector3d(18 * R, 0., 0.));
  EXPECT_NEAR(end.Elements().position.y[5], 5 * R + v * 500 * 1e-5, 1e-15);
  const std::vector<std::string> rows = Lines(ReadText(run.OutDir() + "/Sensors.txt"));
  ASSERT_EQ(rows.size(), 501u);
  long firstGone = -1, secondGone = -1;
  for (std::size_t l = 1; l < rows.size(); ++l) {
    const std::vector<std::string> f = Fields(rows[l]);
    const long iteration = std::stol(f[0]);
    EXPECT_NEAR(std::stod(f[3]), v * iteration * 1e-5, 1e-15) << iteration; // no jump
    const double count = std::stod(f[5]);
    if (count < 8. && firstGone < 0) firstGone = iteration;
    if (count < 7. && secondGone < 0) secondGone = iteration;
  }
  // At iteration n (before the integration) a centre is at x0 + v n dt: past L from n = 155.
  EXPECT_EQ(firstGone, 155);
  EXPECT_EQ(secondGone, 355);
}

TEST(PluginsLapping, BadInputsOfTheLappingPluginsGiveClearErrors) {
  // Each error names the plugin's line and says what to do, before anything runs.
  DEM::DiscreteDomain d;
  d.CreateElementSet("Ball").Add(d.AddSphere({0., 0., 0.}, 1., 1000.));
  const auto error = [&](const std::string& plugin) {
    return Case(d, General(1, 1e-6) + Phase("Processing", {plugin})).Error();
  };
  const struct {
    std::string plugin, words;
  } cases[] = {
      {"<PlugIn Id=\"SetPeriodicity\" Axes=\"xq\" LengthX=\"10\"/>", "does not name axes"},
      {"<PlugIn Id=\"SetPeriodicity\" Axes=\"x\"/>", "needs a positive finite period"},
      {"<PlugIn Id=\"SetPeriodicity\" Axes=\"x\" LengthX=\"3\"/>", "four times the largest radius"},
      {"<PlugIn Id=\"DetectWear\" Remove=\"yes\"/>", "the domain is not periodic"},
      {"<PlugIn Id=\"DriveAbrasives\" Set=\"Ball\" Tool=\"Ball\"/>", "must hold one plane"},
      {"<PlugIn Id=\"DriveAbrasives\" Set=\"Ball\" Tool=\"Ball\" DriveAxis=\"W\"/>",
       "'W' is not an axis"},
      {"<PlugIn Id=\"ApplyTopWall\" Set=\"Ball\" PreloadMass=\"1.6\"/>",
       "PreloadMass and SampleRadius go together"},
      {"<PlugIn Id=\"ApplyTopWall\" Set=\"Ball\" PreloadMass=\"1.6\" SampleRadius=\"0.02\"/>",
       "eq 4.16 needs the block's section"},
      {"<PlugIn Id=\"SaveOnEvent\" Threshold=\"1.5\"/>", "a stress ratio in (0, 1]"},
      {"<PlugIn Id=\"DetectSurface\" Spacing=\"-1\"/>", "the spacing must be 0"},
  };
  for (const auto& c : cases) {
    const std::string message = error(c.plugin);
    EXPECT_TRUE(Contains(message, c.words)) << c.plugin << "\n" << message;
    EXPECT_TRUE(Contains(message, "case.inp:")) << c.plugin << "\n" << message; // the line
  }
}
