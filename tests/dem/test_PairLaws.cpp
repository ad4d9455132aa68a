// Materials, plane elements and the pair-law table of the contacts (thesis §4.3.3, Tables 4.2
// and 4.3, eqs 4.1-4.7) against closed forms.
#include "ContactImpact.hpp"

#include "GranOO/DEM/ContactLaw.hpp"
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"
#include "GranOO/DEM/VtkFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include <unistd.h>

namespace {

using DEM::ContactPairLaw;
using DEM::ContactUpdate;
using DEM::DiscreteDomain;
using DEM::Material;
using Eigen::Vector3d;

const Material Glass{"Glass", 70e9, 0.22, 2500.};
const Material Steel{"Steel", 210e9, 0.3, 7800.};

TEST(Materials, HertzStaticForceOfTwoMaterials) {
  // F = (4/3) E* sqrt(R*) delta^1.5 with 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 and
  // 1/R* = 1/R1 + 1/R2 (eqs 4.5-4.7), by hand for glass on steel: E* = 55.78 GPa.
  const double r1 = 1e-3, r2 = 3e-3;
  const double eStar = 1. / ((1. - 0.22 * 0.22) / 70e9 + (1. - 0.3 * 0.3) / 210e9);
  const double rStar = r1 * r2 / (r1 + r2);
  for (const double delta : {1e-9, 1e-7, 3e-6}) {
    DiscreteDomain d;
    d.AddSphere(Vector3d::Zero(), r1, 1.);
    d.AddSphere(Vector3d(r1 + r2 - delta, 0, 0), r2, 1.);
    d.SetMaterial(0, d.AddMaterial(Glass));
    d.SetMaterial(1, d.AddMaterial(Steel));
    ContactUpdate update("Hertz", {0., 0.}); // E = 0: the elements' materials
    update.Check(d);
    update.Apply(d);
    ASSERT_EQ(d.ContactCount(), 1u);
    const double expected = 4. / 3. * eStar * std::sqrt(rStar) * std::pow(delta, 1.5);
    EXPECT_NEAR(d.Elements().force.x[1], expected, 1e-9 * expected) << delta;
    EXPECT_NEAR(d.Elements().force.x[0], -expected, 1e-9 * expected);
    // The masses are the materials' densities.
    EXPECT_NEAR(d.Elements().mass[1], 7800. * 4. / 3. * M_PI * r2 * r2 * r2, 1e-12);
  }
}

TEST(Materials, ContinuousContactOfTwoMaterialsIsTwoBlocksInSeries) {
  // K_n = 4 E_n R_n (eq 4.2), K = K1 K2 / (K1 + K2) (eq 4.3); against a plane, K = K_sphere.
  const double r1 = 1e-3, r2 = 2e-3, delta = 1e-7;
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), r1, 1.);
  d.AddSphere(Vector3d(r1 + r2 - delta, 0, 0), r2, 1.);
  d.AddPlane(Vector3d(-r1 + delta, 0, 0), Vector3d::UnitX()); // touches sphere 0 only
  d.SetMaterial(0, d.AddMaterial(Glass));
  d.SetMaterial(1, d.AddMaterial(Steel));
  d.SetMaterial(2, d.AddMaterial(Steel));
  ContactUpdate update("Continuous", {0.});
  update.Apply(d);
  ASSERT_EQ(d.ContactCount(), 2u);
  const double k1 = 4. * 70e9 * r1, k2 = 4. * 210e9 * r2;
  const double series = k1 * k2 / (k1 + k2);
  EXPECT_NEAR(d.Elements().force.x[1], series * delta, 1e-9 * k1 * delta);
  EXPECT_NEAR(d.Elements().force.x[0], (k1 - series) * delta, 1e-9 * k1 * delta);
}

TEST(Materials, AreCheckedAndNamedOnce) {
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), 1e-3, 1.);
  EXPECT_EQ(d.AddMaterial(Glass), 1);
  EXPECT_EQ(d.AddMaterial(Glass), 1); // the same material again
  Material other = Glass;
  other.youngModulus = 71e9;
  EXPECT_THROW(d.AddMaterial(other), Util::Error); // same name, other values
  for (const Material& bad : {Material{"A", -1., 0.2, 1.}, Material{"B", 1e9, 0.6, 1.},
                              Material{"C", 1e9, 0.2, 0.}, Material{"", 1e9, 0.2, 1.}})
    EXPECT_THROW(d.AddMaterial(bad), Util::Error) << bad.name;
  // A law told to read materials refuses, before any step, an element without one.
  ContactUpdate update("Hertz", {0., 0.});
  try {
    update.Check(d);
    FAIL() << "no error";
  } catch (const Util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("element 0"), std::string::npos) << e.what();
  }
}

// A sphere of radius r dropped at speed v on a plane under `update`: the time in contact, the
// largest overlap and the restitution.
ContactTest::Impact DropOnPlane(ContactUpdate& update, double r, double v, double dt) {
  DiscreteDomain d;
  d.AddPlane(Vector3d(0.3, 0., -0.2), Vector3d::UnitY());
  d.AddSphere(Vector3d(0., r + 1e-9, 0.), r, 1.);
  d.SetMaterial(0, d.AddMaterial(Steel));
  d.SetMaterial(1, d.AddMaterial(Glass));
  d.Elements().velocity.Set(1, Vector3d(0., -v, 0.));
  d.timeStep = dt;
  ContactTest::Impact out = ContactTest::RunImpact(update, d);
  out.restitution = d.Elements().velocity.y[1] / v;
  EXPECT_EQ(d.Elements().position.Get(0), Vector3d(0.3, 0., -0.2)); // the plane never moves
  EXPECT_TRUE(std::isfinite(d.energy.kineticLinear));
  return out;
}

TEST(PlaneContact, HertzImpactOfASphereOnAPlane) {
  // Glass sphere on a steel plane: m* = m, R* = R (eq 4.7), E* of the two materials. Contact
  // time 2.8683 (m*^2 / (R* E*^2 v))^(1/5), delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
  // (Johnson, Contact Mechanics, §11.4), elastic rebound.
  const double r = 1e-3, v = 1., m = 2500. * 4. / 3. * M_PI * r * r * r;
  const double eStar = DEM::ContactLaw::EffectiveModulus(70e9, 0.22, 210e9, 0.3);
  const double contactTime = 2.8683 * std::pow(m * m / (r * eStar * eStar * v), 0.2);
  const double deltaMax = std::pow(15. * m * v * v / (16. * eStar * std::sqrt(r)), 0.4);
  ContactUpdate hertz("Hertz", {0., 0.});
  const ContactTest::Impact b = DropOnPlane(hertz, r, v, contactTime / 2000.);
  EXPECT_NEAR(b.contactTime, contactTime, 0.005 * contactTime);
  EXPECT_NEAR(b.maxOverlap, deltaMax, 0.005 * deltaMax);
  EXPECT_NEAR(b.restitution, 1., 1e-4);
}

TEST(PlaneContact, DampingUsesTheSpheresMass) {
  // Continuous law, K = 4 E R against a rigid plane, M = m (Table 4.3): at alpha = 0.1 the
  // restitution is exp(-pi alpha / sqrt(1 - alpha^2)) = 0.729.
  const double r = 1e-3, m = 2500. * 4. / 3. * M_PI * r * r * r, k = 4. * 70e9 * r;
  const double alpha = 0.1, expected = std::exp(-M_PI * alpha / std::sqrt(1. - alpha * alpha));
  ContactUpdate damped("Continuous", {0.}, {alpha});
  const ContactTest::Impact b = DropOnPlane(damped, r, 1., M_PI * std::sqrt(m / k) / 1000.);
  EXPECT_NEAR(b.restitution, expected, 0.01 * expected);
  EXPECT_NEAR(b.contactTime, M_PI * std::sqrt(m / k), 0.01 * M_PI * std::sqrt(m / k));
}

TEST(PlaneContact, PlaneIsAHalfSpaceAlongItsNormal) {
  // Tilted plane through p with normal n: a sphere at signed distance s overlaps by r - s,
  // along n, wherever it is behind the plane; beyond r it does not touch.
  const Vector3d p(1e-3, 2e-3, -1e-3), n = Vector3d(1., 2., 2.) / 3.;
  const double r = 1e-3, k = 1e6;
  for (const double s : {0.9e-3, 0.2e-3, -0.5e-3, -3e-3, 1.1e-3}) {
    DiscreteDomain d;
    d.AddPlane(p, 3. * n);
    d.AddSphere(p + s * n + 5e-3 * n.unitOrthogonal(), r, 1000.);
    ContactUpdate update("LinearSpring", {k});
    update.Apply(d);
    if (s >= r) {
      EXPECT_EQ(d.ContactCount(), 0u);
      continue;
    }
    ASSERT_EQ(d.ContactCount(), 1u) << s;
    EXPECT_EQ(d.Contacts().first[0], 0u); // the plane first, normal n towards the sphere
    EXPECT_NEAR(d.Contacts().overlap[0], r - s, 1e-15);
    EXPECT_LT((d.Elements().force.Get(1) - k * (r - s) * n).norm(), 1e-12 * k * r);
  }
}

TEST(PlaneContact, APlaneKeepsItsImposedMotion) {
  // Infinite mass: a pressed plane keeps the velocity it was given, and its kinetic energy is
  // not the system's.
  DiscreteDomain d;
  const std::uint32_t plane = d.AddPlane(Vector3d::Zero(), Vector3d::UnitY());
  d.AddSphere(Vector3d(0, 0.9e-3, 0), 1e-3, 2500.);
  d.Elements().velocity.Set(plane, Vector3d(0.5, 0., 0.));
  d.Elements().velocity.Set(1, Vector3d(0., -0.1, 0.));
  d.timeStep = 1e-8;
  ContactUpdate update("LinearSpring", {1e5});
  for (int s = 0; s < 1000; ++s) {
    d.Elements().force.Fill(0.);
    d.Elements().torque.Fill(0.);
    update.Apply(d);
    DEM::VelocityVerlet::IntegrateLinear(d);
    DEM::VelocityVerlet::IntegrateAngular(d);
  }
  EXPECT_EQ(d.Elements().velocity.Get(plane), Vector3d(0.5, 0., 0.));
  EXPECT_NEAR(d.Elements().position.x[plane], 0.5 * 1000 * 1e-8, 1e-15);
  EXPECT_EQ(d.Elements().position.y[plane], 0.);
  const double sphere = 0.5 * d.Elements().mass[1] * d.Elements().velocity.Get(1).squaredNorm();
  EXPECT_NEAR(d.energy.kineticLinear, sphere, 1e-12 * sphere);
  EXPECT_THROW(d.AddBond(0, 1), Util::Error); // a plane is not bonded
  EXPECT_THROW(d.SetDensity(plane, 1000.), Util::Error);
}

// Four spheres in a row, each touching the next: A0 - B1 - C2 - A3 (A twice).
DiscreteDomain Row() {
  DiscreteDomain d;
  for (int i = 0; i < 4; ++i) d.AddSphere(Vector3d(1.9e-3 * i, 0, 0), 1e-3, 1000.);
  d.CreateElementSet("A").Add(0);
  d.CreateElementSet("B").Add(1);
  d.CreateElementSet("C").Add(2);
  d.ElementSetRef("A").Add(3);
  return d;
}

TEST(ContactUpdate, GrowingSpheresMeetTheirNewNeighbours) {
  // Two still spheres 3 radii of gap apart, far beyond the skin: no contact; grown until they
  // overlap by 1e-6, the Verlet list must be rebuilt and find them.
  DiscreteDomain d;
  d.AddSphere(Vector3d::Zero(), 1e-3, 1000.);
  d.AddSphere(Vector3d(5e-3, 0, 0), 1e-3, 1000.);
  ContactUpdate update("LinearSpring", {1e3});
  update.Apply(d);
  EXPECT_EQ(d.ContactCount(), 0u);
  for (int step = 1; step <= 100; ++step) { // a slow growth, as a packing protocol does
    for (std::uint32_t i = 0; i < 2; ++i) d.Elements().radius[i] = 1e-3 + step * (1.5e-3 + 5e-7) / 100;
    d.Elements().force.Fill(0.);
    update.Apply(d);
  }
  ASSERT_EQ(d.ContactCount(), 1u);
  EXPECT_NEAR(d.Contacts().overlap[0], 1e-6, 1e-15);
}

TEST(PairTable, TheFirstMatchingRowChoosesTheLaw) {
  // A/B: spring k1; A/Global: none (so C/A does not touch); any other pair: spring k2.
  const double k1 = 1e3, k2 = 7e3, overlap = 0.1e-3;
  std::vector<ContactPairLaw> table{
      {"B", "A", "LinearSpring", {k1}, 0.3, {}}, // written B/A: the order of a row's sets is free
      {"A", "Global", "None", {}, {}, {}},
      {"Global", "Global", "LinearSpring", {k2}, {}, {}},
  };
  DiscreteDomain d = Row();
  ContactUpdate update(table, {0.05});
  update.Check(d);
  update.Apply(d);
  const DEM::ContactArrays& c = d.Contacts();
  ASSERT_EQ(c.Size(), 2u); // A0-B1 and B1-C2; C2-A3 has no law
  EXPECT_EQ(c.first[0], 0u);
  EXPECT_NEAR(c.normalForce[0], k1 * overlap, 1e-9 * k1 * overlap);
  EXPECT_EQ(c.lawNames[c.law[0]], "LinearSpring");
  EXPECT_EQ(c.first[1], 1u);
  EXPECT_NEAR(c.normalForce[1], k2 * overlap, 1e-9 * k2 * overlap);
  EXPECT_NEAR(d.Elements().force.x[3], 0., 1e-300);
  // Each row has its own damping ratio (eq 4.8): c = 2 alpha sqrt(K m1 m2 / (m1 + m2)).
  const double m = d.Elements().mass[0];
  EXPECT_NEAR(c.damping[0], 2. * 0.3 * std::sqrt(k1 * 0.5 * m), 1e-9 * c.damping[0]);
  EXPECT_NEAR(c.damping[1], 2. * 0.05 * std::sqrt(k2 * 0.5 * m), 1e-9 * c.damping[1]);
}

TEST(PairTable, ForcesOverThousandsOfContactsAreThePairSumsOfTheirRows) {
  // A cloud at rest (no damping, no friction force yet) with A/A Hertz, A/B a spring and B/B
  // none: every element's force is the sum over all pairs of the closed forms of eqs 4.1 and
  // 4.5, by brute force. Thousands of contacts of interleaved rows cross the pass's tiles.
  const double r = 1e-3, k = 2e4, eStar = 70e9 / (2. * (1. - 0.2 * 0.2));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0., 1.);
  DiscreteDomain d;
  DEM::ElementSet &a = d.CreateElementSet("A"), &b = d.CreateElementSet("B");
  for (int i = 0; i < 2500; ++i) {
    const double radius = (i % 7 == 0 ? 1.8 : 1.) * r;
    const std::uint32_t e = d.AddSphere(0.03 * Vector3d(u(rng), u(rng), u(rng)), radius, 2500.);
    (i % 3 == 0 ? b : a).Add(e);
  }
  DEM::ContactOptions options;
  options.friction = 0.4;
  ContactUpdate update(std::vector<ContactPairLaw>{{"A", "A", "Hertz", {70e9, 0.2}, 0.1, {}},
                                                   {"A", "B", "LinearSpring", {k}, 0.2, {}},
                                                   {"B", "B", "None", {}, {}, {}}},
                       options);
  update.Check(d);
  update.Apply(d);
  const DEM::ElementArrays& e = d.Elements();
  std::vector<bool> inB(e.Size(), false);
  for (const std::uint32_t i : b) inB[i] = true;
  std::vector<Vector3d> expected(e.Size(), Vector3d::Zero());
  std::size_t pairs = 0;
  for (std::uint32_t i = 0; i < e.Size(); ++i)
    for (std::uint32_t j = i + 1; j < e.Size(); ++j) {
      const Vector3d between = e.position.Get(j) - e.position.Get(i);
      const double delta = e.radius[i] + e.radius[j] - between.norm();
      if (delta <= 0. || (inB[i] && inB[j])) continue;
      const double rStar = e.radius[i] * e.radius[j] / (e.radius[i] + e.radius[j]);
      const double f = inB[i] || inB[j] ? k * delta
                                        : 4. / 3. * eStar * std::sqrt(rStar) * std::pow(delta, 1.5);
      expected[j] += f * between.normalized();
      expected[i] -= f * between.normalized();
      ++pairs;
    }
  ASSERT_GT(pairs, 1000u);
  EXPECT_EQ(d.ContactCount(), pairs);
  double scale = 0., worst = 0.;
  for (std::uint32_t i = 0; i < e.Size(); ++i) {
    scale = std::max(scale, expected[i].norm());
    worst = std::max(worst, (e.force.Get(i) - expected[i]).norm());
    EXPECT_EQ(e.torque.Get(i), Vector3d::Zero()) << i; // no sliding velocity, no spring yet
  }
  EXPECT_LT(worst, 1e-12 * scale);
}

TEST(PairTable, UnknownSetsAndLawsAreReported) {
  DiscreteDomain d = Row();
  ContactUpdate update(std::vector<ContactPairLaw>{{"Abrasive", "A", "LinearSpring", {1.}, {}, {}}});
  try {
    update.Check(d);
    FAIL() << "no error";
  } catch (const Util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("Abrasive"), std::string::npos);
    EXPECT_NE(e.Hint().find("A, B, C"), std::string::npos) << e.Hint();
  }
  EXPECT_THROW(ContactUpdate(std::vector<ContactPairLaw>{{"A", "B", "Hurtz", {1.}, {}, {}}}),
               Util::Error);
  EXPECT_THROW(ContactUpdate(std::vector<ContactPairLaw>{{"A", "B", "LinearSpring", {1.}, 1.5, {}}}),
               Util::Error);
}

TEST(PlaneElement, SurvivesTheDomainFile) {
  DiscreteDomain d;
  d.AddSphere(Vector3d(0, 1e-3, 0), 1e-3, 1.);
  d.AddPlane(Vector3d(0, -1e-3, 0), Vector3d(0, 1, 1));
  d.SetMaterial(0, d.AddMaterial(Glass));
  d.SetMaterial(1, d.AddMaterial(Steel));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("granoo_plane_" + std::to_string(::getpid()) +
                                                 ".gdd")).string();
  DEM::DomainFile::Save(d, path);
  const DiscreteDomain back = DEM::DomainFile::Load(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(back == d);
  EXPECT_TRUE(back.Elements().IsPlane(1));
  EXPECT_EQ(back.Elements().MaterialOf(1), Steel);
  EXPECT_LT((back.Elements().PlaneNormal(1) - Vector3d(0, 1, 1).normalized()).norm(), 1e-15);
  // A plane given a finite mass is a kind this build cannot simulate: not saved (nor loaded).
  DiscreteDomain heavy = d;
  heavy.Elements().mass[1] = 1.;
  EXPECT_THROW(DEM::DomainFile::Save(heavy, path), Util::Error);
  DiscreteDomain unnamed = d;
  unnamed.Elements().material[0] = 3; // two materials only
  EXPECT_THROW(DEM::DomainFile::Save(unnamed, path), Util::Error);
}

// The value of attribute `name` in the first tag of xml that has it.
std::string Attribute(const std::string& xml, const std::string& tag, const std::string& name) {
  const std::size_t at = xml.find(name + "=\"", xml.find(tag));
  const std::size_t start = at + name.size() + 2;
  return xml.substr(start, xml.find('"', start) - start);
}

TEST(PlaneElement, IsAQuadCellInTheVtkOutput) {
  DiscreteDomain d;
  for (int i = 0; i < 3; ++i) d.AddSphere(Vector3d(2e-3 * i, 1e-3, 0), 1e-3, 1.);
  d.AddBond(0, 1);
  d.AddPlane(Vector3d(0, 0, 0), Vector3d::UnitY());
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("granoo_plane_" + std::to_string(::getpid()) + ".vtu")).string();
  DEM::VtkFile().Save(d, path);
  std::ifstream in(path, std::ios::binary);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  EXPECT_EQ(Attribute(xml, "<Piece", "NumberOfPoints"), "8");  // 4 elements + 4 corners
  EXPECT_EQ(Attribute(xml, "<Piece", "NumberOfCells"), "6");   // 4 vertices, 1 line, 1 quad
  const std::size_t data = xml.find("<AppendedData encoding=\"raw\">\n_") + 31;
  const auto bytesOf = [&](const std::string& array) {
    const std::size_t offset = std::stoul(Attribute(xml, "Name=\"" + array + "\"", "offset"));
    return xml.substr(data + offset + 8, std::stoul(Attribute(xml, "Name=\"" + array + "\"",
                                                              "NumberOfTuples")));
  };
  EXPECT_EQ(bytesOf("types"), std::string("\x01\x01\x01\x01\x03\x09", 6));
  EXPECT_EQ(bytesOf("CellKind"), std::string("\x00\x00\x00\x00\x01\x02", 6));
  // The corners lie on the plane y = 0, around the projected centre of the spheres' box
  // (2e-3, 0, 0), half as wide as its diagonal (4e-3 m).
  const std::string points = xml.substr(data + std::stoul(Attribute(xml, "Name=\"Points\"",
                                                                    "offset")) + 8, 8 * 3 * 8);
  double corner[3];
  for (int k = 4; k < 8; ++k) {
    std::memcpy(corner, points.data() + 24 * k, 24);
    EXPECT_NEAR(corner[1], 0., 1e-15);
    EXPECT_NEAR(std::hypot(corner[0] - 2e-3, corner[2]), std::sqrt(2.) * 2e-3, 1e-15);
  }
}

} // namespace

#ifdef _OPENMP
#include <omp.h>
#include <random>

namespace {

// 6000 spheres in a box on a plane, 5 % of them three times larger, under a two-row table
// with friction: the state after a few steps with `threads` threads.
DiscreteDomain Crowd(int threads) {
  DiscreteDomain d;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0., 1.);
  const double r = std::cbrt(5.2 / (6000 * 32. / 3. * M_PI)) * 1e-2;
  d.AddPlane(Vector3d(0, 0.2 * r, 0), Vector3d::UnitY());
  DEM::ElementSet& big = d.CreateElementSet("Big");
  for (int i = 0; i < 6000; ++i) {
    const std::uint32_t k =
        d.AddSphere(1e-2 * Vector3d(u(rng), u(rng), u(rng)), (i % 20 == 0 ? 3. : 1.) * r, 2500.);
    d.Elements().velocity.Set(k, 0.01 * Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
    if (i % 20 == 0) big.Add(k);
  }
  d.timeStep = 1e-7;
  DEM::ContactOptions options;
  options.dampingRatio = 0.1;
  options.friction = 0.3;
  ContactUpdate update(std::vector<ContactPairLaw>{{"Big", "Global", "Hertz", {70e9, 0.2}, {}, {}},
                                                   {"Global", "Global", "LinearSpring", {1e5}, 0.2,
                                                    0.5}},
                       options);
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  for (int s = 0; s < 20; ++s) {
    d.Elements().force.Fill(0.);
    d.Elements().torque.Fill(0.);
    update.Apply(d);
    DEM::VelocityVerlet::IntegrateLinear(d);
    DEM::VelocityVerlet::IntegrateAngular(d);
  }
  omp_set_num_threads(before);
  return d;
}

TEST(ContactUpdate, ParallelForcesEqualTheSerialOnesAndRepeat) {
  const DiscreteDomain serial = Crowd(1), parallel = Crowd(2), again = Crowd(2);
  ASSERT_GT(serial.ContactCount(), 2048u); // the parallel path runs
  EXPECT_EQ(parallel.Contacts().first, serial.Contacts().first);
  EXPECT_EQ(parallel.Contacts().second, serial.Contacts().second);
  EXPECT_EQ(parallel.Contacts().law, serial.Contacts().law);
  // The same sums in another order: equal to round-off.
  const DEM::ElementArrays &a = serial.Elements(), &b = parallel.Elements();
  double scale = 0., worst = 0.;
  for (std::uint32_t i = 1; i < a.Size(); ++i) {
    scale = std::max(scale, a.force.Get(i).norm());
    worst = std::max(worst, (a.force.Get(i) - b.force.Get(i)).norm());
  }
  EXPECT_LT(worst, 1e-12 * scale);
  double torqueScale = 0., torqueWorst = 0.; // the friction's torques too
  for (std::uint32_t i = 1; i < a.Size(); ++i) {
    torqueScale = std::max(torqueScale, a.torque.Get(i).norm());
    torqueWorst = std::max(torqueWorst, (a.torque.Get(i) - b.torque.Get(i)).norm());
  }
  EXPECT_GT(torqueScale, 0.);
  EXPECT_LT(torqueWorst, 1e-12 * torqueScale);
  EXPECT_TRUE(again == parallel); // deterministic for a fixed thread count
}

} // namespace
#endif
