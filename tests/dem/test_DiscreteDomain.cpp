// Storage, handles and named sets of a DiscreteDomain (thesis §2.4.2).
#include "GranOO/DEM/BeamBond.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/DiscreteElement.hpp"
#include "GranOO/DEM/StorageBytes.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using DEM::DiscreteDomain;
using Eigen::Vector3d;

DiscreteDomain Chain(int n, double r = 1e-3) {
  DiscreteDomain d;
  for (int i = 0; i < n; ++i) d.AddSphere(Vector3d(2. * r * i, 0, 0), r, 2000.);
  for (int i = 0; i + 1 < n; ++i) d.AddBond(i, i + 1);
  return d;
}

TEST(DiscreteDomain, SphereMassAndInertia) {
  DiscreteDomain d;
  const double r = 2e-3, rho = 2201.;
  DEM::DiscreteElement e = d.Element(d.AddSphere(Vector3d(1, 2, 3), r, rho));
  const double mass = rho * 4. / 3. * M_PI * r * r * r; // by hand
  EXPECT_NEAR(e.GetMass(), mass, 1e-15 * mass);
  EXPECT_NEAR(e.GetInertia(), 0.4 * mass * r * r, 1e-15 * mass * r * r); // 2/5 m r^2
  e.SetDensity(2. * rho);
  EXPECT_NEAR(e.GetMass(), 2. * mass, 2e-15 * mass);
  EXPECT_EQ(e.GetGravityCenter().GetEigen(), Vector3d(1, 2, 3));
  EXPECT_THROW(d.AddSphere(Vector3d::Zero(), -1., rho), Util::Error);
  EXPECT_THROW(d.AddSphere(Vector3d::Zero(), r, 0.), Util::Error);
}

TEST(DiscreteDomain, HandlesAreViewsOverTheArrays) {
  DiscreteDomain d = Chain(3);
  DEM::DiscreteElement e = d.Element(1);
  e.SetVelocity(Geom::Vector(1., 2., 3.));
  EXPECT_EQ(d.Elements().velocity.Get(1), Vector3d(1, 2, 3));
  e.AddForce(Geom::Vector(0., 0., 5.));
  EXPECT_EQ(d.Elements().force.z[1], 5.);
  EXPECT_EQ(e.GetBondList(), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(d.GetBond(1).GetOtherElement(1), 2u);
  d.MakeBeam(0, 1e9, 0.3, 0.5, 1e7);
  DEM::BeamBond beam(d, 0);
  EXPECT_DOUBLE_EQ(beam.GetRadius(), 0.5e-3); // r_mu = ratio (r1 + r2) / 2, eq 3.5
  EXPECT_DOUBLE_EQ(beam.GetRestLength(), 2e-3);
}

// The object API checks its indices in every build (not only with GRANOO_CONTRACTS): a user
// plugin's bad index is an error naming the call, the index and the count.
TEST(DiscreteDomain, ObjectApiChecksIndicesInEveryBuild) {
  DiscreteDomain d = Chain(3); // elements 0-2, bonds 0-1
  auto expectError = [](auto call, const std::string& needle) {
    try {
      call();
      ADD_FAILURE() << "no error, expected '" << needle << "'";
    } catch (const Util::Error& e) {
      EXPECT_NE(e.Message().find(needle), std::string::npos) << e.what();
    }
  };
  expectError([&] { d.Element(3); }, "DiscreteElement: element index 3 out of range (3 elements)");
  expectError([&] { DEM::DiscreteElement(d, 7); }, "element index 7 out of range");
  expectError([&] { d.GetBond(2); }, "Bond: bond index 2 out of range (2 bonds)");
  expectError([&] { d.SetDensity(3, 2000.); }, "SetDensity: element index 3");
  expectError([&] { d.SetMaterial(5, 1); }, "SetMaterial: element index 5");
  expectError([&] { d.MakeBeam(2, 1e9, 0.3, 0.5, 1e7); }, "SetBondLaw: bond index 2");
  expectError([&] { d.MakeSpring(9, 1.); }, "SetBondLaw: bond index 9");
  expectError([&] { d.Break(2); }, "Break: bond index 2");
  expectError([&] { d.SetsOfElement(3); }, "SetsOfElement: element index 3");
  expectError([&] { d.SetsOfBond(4); }, "SetsOfBond: bond index 4");
  expectError([&] { DEM::BeamBond(d, 2); }, "bond index 2 out of range");
  expectError([&] { d.GetBond(1).GetOtherElement(0); }, "element 0 is not an end of bond 1");
  // The last valid indices work.
  EXPECT_EQ(d.Element(2).GetIndex(), 2u);
  EXPECT_EQ(d.GetBond(1).GetSecond(), 2u);
}

TEST(DiscreteDomain, SetsAreUniqueFoundByIdAndListedByTheirObjects) {
  DiscreteDomain d = Chain(5);
  d.CreateElementSet("xMin").Add(0);
  d.CreateElementSet("ends").Add(0);
  d.ElementSetRef("ends").Add(4);
  EXPECT_THROW(d.CreateElementSet("xMin"), Util::Error);   // ids are unique
  EXPECT_THROW(d.CreateElementSet("Global"), Util::Error); // reserved
  EXPECT_EQ(d.GetElementSet("Global").Size(), 5u);         // the global set holds everything
  EXPECT_EQ(d.GetElementSet("Cylinder-xMin").Items(), std::vector<std::uint32_t>{0}); // thesis id
  EXPECT_EQ(d.Element(0).GetSets(), (std::vector<std::string>{"Global", "ends", "xMin"}));
  EXPECT_EQ(d.Element(2).GetSets(), std::vector<std::string>{"Global"});
  try {
    d.GetElementSet("xMax");
    FAIL() << "unknown set accepted";
  } catch (const Util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("known sets: Global, ends, xMin"), std::string::npos);
  }
}

TEST(DiscreteDomain, DestroyedObjectsLeaveEverySet) {
  DiscreteDomain d = Chain(5);
  d.CreateElementSet("ends").Add(0);
  d.ElementSetRef("ends").Add(4);
  d.CreateElementSet("middle").Add(2);
  d.CreateBondSet("last").Add(3);
  d.RemoveElements({0, 2});
  ASSERT_EQ(d.ElementCount(), 3u);
  // Old elements 1, 3, 4 are now 0, 1, 2; bonds touching 0 or 2 are gone (old 0, 1, 2).
  EXPECT_EQ(d.GetElementSet("ends").Items(), std::vector<std::uint32_t>{2});
  EXPECT_TRUE(d.GetElementSet("middle").Empty());
  ASSERT_EQ(d.BondCount(), 1u);
  EXPECT_EQ(d.Bonds().first[0], 1u);
  EXPECT_EQ(d.Bonds().second[0], 2u);
  EXPECT_EQ(d.GetBondSet("last").Items(), std::vector<std::uint32_t>{0});
  EXPECT_DOUBLE_EQ(d.Elements().position.x[0], 2e-3);
}

TEST(DiscreteDomain, BondRestGeometryMakesARelaxedBond) {
  DiscreteDomain d;
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(0.7, Vector3d(1, 1, 0).normalized()));
  const Eigen::Quaterniond q2(Eigen::AngleAxisd(-2.1, Vector3d(0, 1, 3).normalized()));
  d.AddSphere(Vector3d::Zero(), 1e-3, 2000., q1);
  d.AddSphere(Vector3d(1e-3, 1.5e-3, 0.2e-3), 1e-3, 2000., q2);
  d.MakeBeam(d.AddBond(0, 1), 1e9, 0.3, 0.6, 1e300);
  const auto& b = d.Bonds();
  const Vector3d u = Vector3d(1e-3, 1.5e-3, 0.2e-3).normalized();
  EXPECT_LT((q1 * b.axis1.Get(0) - u).norm(), 1e-15);  // axis 1 points to element 2
  EXPECT_LT((q2 * b.axis2.Get(0) + u).norm(), 1e-15);  // axis 2 points to element 1
  EXPECT_LT(std::abs((q1 * b.reference1.Get(0)).dot(u)), 1e-15);
  EXPECT_LT((q1 * b.reference1.Get(0) - q2 * b.reference2.Get(0)).norm(), 1e-15);
}

} // namespace

TEST(DiscreteDomainRemoval, ContactsBetweenRemainingElementsStayRenumbered) {
  // Three spheres in a row touching 0-1 and 1-2; removing element 0 drops contact 0-1 and
  // keeps 1-2 as 0-1 with its state (overlap, friction spring); the renumbering is published.
  DEM::DiscreteDomain d;
  for (int i = 0; i < 3; ++i) d.AddSphere({1.9 * i, 0., 0.}, 1., 1000.);
  DEM::ContactArrays& c = d.Contacts();
  c.first = {0, 1}, c.second = {1, 2}, c.law = {0, 0};
  c.overlap = {0.1, 0.2}, c.stiffness = {1., 1.}, c.damping = {0., 0.};
  c.normalForce = {1., 2.}, c.tangent = {1., 1.};
  for (auto* a : {&c.normal, &c.shear, &c.tangentialForce}) a->Resize(2);
  c.shear.Set(1, {0., 3e-6, 0.});
  const std::uint64_t before = d.Removals();
  d.RemoveElements({0});
  EXPECT_EQ(d.Removals(), before + 1);
  EXPECT_EQ(d.LastElementRenumbering(), (std::vector<std::uint32_t>{UINT32_MAX, 0, 1}));
  ASSERT_EQ(d.ContactCount(), 1u);
  EXPECT_EQ(c.first[0], 0u);
  EXPECT_EQ(c.second[0], 1u);
  EXPECT_EQ(c.overlap[0], 0.2);
  EXPECT_EQ(c.shear.Get(0), Eigen::Vector3d(0., 3e-6, 0.));
}

// The step's bytes per element and per bond, counted by hand from the declared arrays.
TEST(StorageBytes, CountsEveryArrayOfTheStep) {
  DiscreteDomain d = Chain(4);
  const DEM::StorageBytes plain = DEM::StorageBytes::Of(d);
  // ElementArrays: 8 three-vectors (24 bytes each), 2 quaternions (32), radius, density,
  // mass and inertia (8 each), material (2), shape (1); the adjacency's start (4).
  EXPECT_EQ(plain.perElement, 8u * 24 + 2 * 32 + 4 * 8 + 2 + 1 + 4);
  // BondArrays: the two ends (4 each), the law (1), the rest frame's 4 three-vectors, the
  // responses' 3 and the break point (24 each), rest length, axial force, stress ratio, break
  // iteration and time, release length (8 each), broken (1); two adjacency entries (4 + 1).
  EXPECT_EQ(plain.perBond, 2u * 4 + 1 + 8 * 24 + 6 * 8 + 1 + 2 * 5);
  d.MakeBeam(0, 1e9, 0.3, 0.5, 1e7);
  const DEM::StorageBytes beams = DEM::StorageBytes::Of(d);
  EXPECT_EQ(beams.perBond - plain.perBond, 10u * 8); // the Beam law's ten columns
  // What the arrays hold is at least what 4 elements and 3 bonds need.
  EXPECT_GE(beams.held, 4 * (beams.perElement - 4) + 3 * (beams.perBond - 10));
}
