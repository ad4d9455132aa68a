// Periodic domains (docs/model.md, "Periodic domains"): bonds and contacts through the nearest
// image, against the same pairs unwrapped, a brute force over images, translations and
// conservation laws.
#include "CubicSample.hpp"

#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/VelocityVerlet.hpp"
#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>

namespace {

using DEM::DiscreteDomain;
using DEM::PeriodicBox;
using Eigen::Vector3d;

constexpr double R = 1e-3; // CubicSample's radius

PeriodicBox Box(const std::string& axes, const Vector3d& lower, const Vector3d& length) {
  PeriodicBox box;
  for (const char c : axes) box.periodic[c - 'x'] = true;
  box.lower = lower;
  box.length = length;
  return box;
}

// The largest gap between the bond responses of two domains with the same bonds, over the
// force scale k_axial L0 (and k_bending for the torques) of each bond.
double LargestBondGap(const DiscreteDomain& a, const DiscreteDomain& b, double axial,
                      double bending) {
  const DEM::BondArrays &p = a.Bonds(), &q = b.Bonds();
  double gap = 0.;
  for (std::size_t k = 0; k < p.Size(); ++k) {
    const double force = axial * p.restLength[k];
    gap = std::max(gap, (p.force1.Get(k) - q.force1.Get(k)).norm() / force);
    gap = std::max(gap, (p.torque1.Get(k) - q.torque1.Get(k)).norm() / bending);
    gap = std::max(gap, (p.torque2.Get(k) - q.torque2.Get(k)).norm() / bending);
  }
  return gap;
}

// A 3 x 3 x 3 beam cluster, strained and rotated (one element beyond the small-angle series),
// and the same cluster wrapped into a periodic box whose corner lies inside it: bonds then
// cross faces, edges and the corner.
struct WrappedCluster {
  DiscreteDomain plain, wrapped;
  double axial = 0., bending = 0.;
};

WrappedCluster MakeWrappedCluster(const std::string& axes) {
  WrappedCluster c;
  c.plain = DisorderedCubicSample(3, 11);
  DEM::ElementArrays& e = c.plain.Elements();
  for (std::uint32_t b = 0; b < c.plain.BondCount(); ++b) c.plain.MakeBeam(b, 7e10, 0.3, 0.6, 0.);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (std::uint32_t i = 0; i < e.Size(); ++i) {
    e.position.Add(i, 0.002 * R * Vector3d(u(rng), u(rng), u(rng)));
    const double angle = i == 13 ? 0.6 : 0.003; // the others within the series
    e.orientation.Set(i, Eigen::Quaterniond(Eigen::AngleAxisd(
                             angle, Vector3d(u(rng), u(rng), u(rng)).normalized())));
  }
  c.wrapped = c.plain;
  const PeriodicBox box = Box(axes, Vector3d(1.1 * R, 2.9 * R, 1.7 * R), Vector3d::Constant(9 * R));
  c.wrapped.SetPeriodicity(box);
  DEM::ElementArrays& w = c.wrapped.Elements();
  for (std::uint32_t i = 0; i < w.Size(); ++i) w.position.Set(i, box.Wrapped(w.position.Get(i)));
  const double r = 0.6 * R;
  c.axial = 7e10 * M_PI * r * r / (2. * R);
  c.bending = 7e10 * M_PI * r * r * r * r / 4. / (2. * R);
  return c;
}

TEST(Periodicity, BondsAcrossFacesAndCornersEqualTheUnwrappedPair) {
  for (const std::string axes : {"xyz", "xz", "y"}) {
    WrappedCluster c = MakeWrappedCluster(axes);
    std::size_t moved = 0; // elements the wrap moved: the bonds that cross the box's faces
    for (std::uint32_t i = 0; i < c.plain.ElementCount(); ++i)
      moved += c.plain.Elements().position.Get(i) != c.wrapped.Elements().position.Get(i);
    ASSERT_GT(moved, 5u) << axes;
    for (DiscreteDomain* d : {&c.plain, &c.wrapped}) {
      d->timeStep = 1e-9;
      DEM::BondUpdate::Apply(*d, {true, false});
    }
    // The vectorised pass handled the wrapped bonds (only element 13's six are beyond it).
    for (DiscreteDomain* d : {&c.plain, &c.wrapped})
      EXPECT_EQ(d->FindBondLaw<DEM::BeamLaw>()->OutOfSeriesCount(), 6u) << axes;
    // Tolerance: a separation rounded at one period (9 R) over a bond of 2 R gives ~1e-15.
    EXPECT_LT(LargestBondGap(c.plain, c.wrapped, c.axial, c.bending), 1e-12) << axes;
    EXPECT_NEAR(c.plain.energy.Strain(), c.wrapped.energy.Strain(),
                1e-12 * c.plain.energy.Strain());
    EXPECT_GT(c.plain.energy.Strain(), 0.);
  }
}

TEST(Periodicity, ContactAcrossACornerEqualsTheUnwrappedPair) {
  const PeriodicBox box = Box("xyz", Vector3d::Zero(), Vector3d::Constant(10 * R));
  const Vector3d p1(0.2 * R, 0.3 * R, 0.1 * R), across(-0.9 * R, -0.8 * R, -1.0 * R);
  DiscreteDomain wrapped, plain;
  wrapped.SetPeriodicity(box);
  wrapped.AddSphere(p1, R, 2500.);
  wrapped.AddSphere(box.Wrapped(p1 + across), 1.5 * R, 2500.);
  plain.AddSphere(p1, R, 2500.);
  plain.AddSphere(p1 + across, 1.5 * R, 2500.);
  ASSERT_GT((wrapped.Elements().position.Get(1) - p1).norm(), 10 * R); // really across
  DEM::ContactUpdate a("Hertz", {7e10, 0.2}), b("Hertz", {7e10, 0.2});
  a.Apply(wrapped);
  b.Apply(plain);
  ASSERT_EQ(wrapped.ContactCount(), 1u);
  ASSERT_EQ(plain.ContactCount(), 1u);
  const double f = plain.Contacts().normalForce[0];
  EXPECT_GT(f, 0.);
  EXPECT_NEAR(wrapped.Contacts().normalForce[0], f, 1e-12 * f);
  for (std::uint32_t i = 0; i < 2; ++i)
    EXPECT_LT((wrapped.Elements().force.Get(i) - plain.Elements().force.Get(i)).norm(), 1e-12 * f);
}

// Spheres of radii R to 3 R scattered in a periodic box, each shifted by a random number of
// periods (positions are unwrapped: any image is a valid position).
DiscreteDomain ScatteredSpheres(const PeriodicBox& box, int count, unsigned seed) {
  DiscreteDomain d;
  d.SetPeriodicity(box);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::uniform_int_distribution<int> shift(-1, 1); // pairs differ by at most 3 periods
  for (int k = 0; k < count; ++k) {
    Vector3d p;
    for (int a = 0; a < 3; ++a) {
      const double extent = box.periodic[a] ? box.length[a] : 12 * R;
      p[a] = box.lower[a] + unit(rng) * extent + (box.periodic[a] ? shift(rng) * extent : 0.);
    }
    d.AddSphere(p, (k % 20 == 0 ? 3. : 1. + 0.3 * unit(rng)) * R, 2500.);
  }
  return d;
}

TEST(Periodicity, ContactListEqualsABruteForceOverAllImages) {
  for (const std::string axes : {"xyz", "xz"}) {
    const PeriodicBox box = Box(axes, Vector3d(-3 * R, 1 * R, 2 * R), Vector3d(16, 14, 15) * R);
    DiscreteDomain d = ScatteredSpheres(box, 400, 3);
    DEM::ContactUpdate update("LinearSpring", {1e5});
    update.Apply(d);
    std::map<std::pair<std::uint32_t, std::uint32_t>, double> found;
    for (std::size_t k = 0; k < d.ContactCount(); ++k)
      found[{d.Contacts().first[k], d.Contacts().second[k]}] = d.Contacts().overlap[k];
    // Every image within three periods of every pair.
    std::map<std::pair<std::uint32_t, std::uint32_t>, double> brute;
    const DEM::ElementArrays& e = d.Elements();
    const int reach[3] = {box.periodic[0] ? 3 : 0, box.periodic[1] ? 3 : 0,
                          box.periodic[2] ? 3 : 0};
    for (std::uint32_t i = 0; i < e.Size(); ++i)
      for (std::uint32_t j = i + 1; j < e.Size(); ++j)
        for (int kx = -reach[0]; kx <= reach[0]; ++kx)
          for (int ky = -reach[1]; ky <= reach[1]; ++ky)
            for (int kz = -reach[2]; kz <= reach[2]; ++kz) {
              const Vector3d image = e.position.Get(j) +
                                     Vector3d(kx * box.length[0], ky * box.length[1],
                                              kz * box.length[2]);
              const double overlap = e.radius[i] + e.radius[j] - (image - e.position.Get(i)).norm();
              if (overlap > 0.) {
                ASSERT_EQ(brute.count({i, j}), 0u) << "two images of one pair touch";
                brute[{i, j}] = overlap;
              }
            }
    ASSERT_GT(brute.size(), 100u) << axes;
    for (const auto& [pair, overlap] : found)
      ASSERT_EQ(brute.count(pair), 1u) << pair.first << "-" << pair.second << " " << overlap
                                       << " " << e.position.Get(pair.first).transpose() << " / "
                                       << e.position.Get(pair.second).transpose();
    ASSERT_EQ(found.size(), brute.size()) << axes;
    for (const auto& [pair, overlap] : brute) {
      ASSERT_EQ(found.count(pair), 1u) << pair.first << "-" << pair.second;
      EXPECT_NEAR(found[pair], overlap, 1e-12 * R); // rounding at a few periods: ~1e-18 m
    }
  }
}

// A periodic crystal: an n^3 cubic lattice of beams whose bonds close across every face.
DiscreteDomain PeriodicCrystal(int n) {
  DiscreteDomain d = DisorderedCubicSample(n, 7);
  d.SetPeriodicity(Box("xyz", Vector3d::Constant(-R), Vector3d::Constant(2. * R * n)));
  auto at = [n](int i, int j, int k) { return static_cast<std::uint32_t>((i * n + j) * n + k); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      d.AddBond(at(n - 1, i, j), at(0, i, j));
      d.AddBond(at(i, n - 1, j), at(i, 0, j));
      d.AddBond(at(i, j, n - 1), at(i, j, 0));
    }
  for (std::uint32_t b = 0; b < d.BondCount(); ++b) d.MakeBeam(b, 7e10, 0.3, 0.6, 0.);
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) // random strain, from the rest state
    d.Elements().position.Add(i, Vector3d::Constant(0.01 * R * std::sin(1.7 * i)));
  d.timeStep = 0.2 * DEM::CriticalTimeStep::Compute(d);
  return d;
}

void Step(DiscreteDomain& d, DEM::ContactUpdate& contacts) {
  d.Elements().force.Fill(0.);
  d.Elements().torque.Fill(0.);
  DEM::BondUpdate::Apply(d, {false, false});
  contacts.Apply(d);
  DEM::VelocityVerlet::IntegrateLinear(d);
  DEM::VelocityVerlet::IntegrateAngular(d);
}

Vector3d Momentum(const DiscreteDomain& d) {
  Vector3d p = Vector3d::Zero();
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    p += d.Elements().mass[i] * d.Elements().velocity.Get(i);
  return p;
}

TEST(Periodicity, TranslatingTheWholeSceneChangesNothing) {
  DiscreteDomain a = PeriodicCrystal(4), b = a;
  const Vector3d shift = Vector3d(0.37, 1.3, -2.71) * a.Periodicity().length.x();
  for (std::uint32_t i = 0; i < b.ElementCount(); ++i) b.Elements().position.Add(i, shift);
  DEM::ContactUpdate ca("Hertz", {7e10, 0.2}), cb("Hertz", {7e10, 0.2});
  for (int s = 0; s < 300; ++s) {
    Step(a, ca);
    Step(b, cb);
  }
  double moved = 0., gap = 0.;
  for (std::uint32_t i = 0; i < a.ElementCount(); ++i) {
    const Vector3d pa = a.Elements().position.Get(i), pb = b.Elements().position.Get(i) - shift;
    moved = std::max(moved, (pa - a.Elements().initialPosition.Get(i)).norm());
    gap = std::max(gap, (pa - pb).norm());
  }
  EXPECT_GT(moved, 1e-3 * R); // the crystal did move
  EXPECT_LT(gap, 1e-9 * moved);
}

TEST(Periodicity, MomentumIsConservedAsElementsCrossTheFaces) {
  DiscreteDomain d = PeriodicCrystal(4);
  const double L = d.Periodicity().length.x();
  const long steps = 400;
  const Vector3d drift = Vector3d(1.3, -0.8, 0.5) * L / (steps * d.timeStep); // > 1/2 period
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i) d.Elements().velocity.Add(i, drift);
  const Vector3d p0 = Momentum(d);
  double scale = 0.;
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    scale += d.Elements().mass[i] * d.Elements().velocity.Get(i).norm();
  DEM::ContactUpdate contacts("Hertz", {7e10, 0.2});
  for (long s = 0; s < steps; ++s) Step(d, contacts);
  long wrapped = 0;
  for (std::uint32_t i = 0; i < d.ElementCount(); ++i)
    wrapped += d.Periodicity().WrapCount(0, d.Elements().position.x[i]) != 0;
  EXPECT_GT(wrapped, 32); // most elements re-entered through a face
  EXPECT_LT((Momentum(d) - p0).norm(), 1e-12 * scale);
}

TEST(Periodicity, AnAbrasiveLeavingAFaceHitsTheSphereBeyondIt) {
  // Two equal spheres, undamped Hertz: the moving one leaves through x = L and strikes the
  // resting one just inside x = 0; momentum is conserved and, the collision being elastic, the
  // velocities are exchanged (to the integration error, 1e-4).
  const double L = 12 * R, v = 10.;
  DiscreteDomain d;
  d.SetPeriodicity(Box("x", Vector3d::Zero(), Vector3d(L, 0, 0)));
  d.AddSphere(Vector3d(L - 0.02 * R, 0, 0), R, 2500.); // crosses x = L, then touches
  d.AddSphere(Vector3d(2.05 * R, 0, 0), R, 2500.);
  d.Elements().velocity.Set(0, Vector3d(v, 0, 0));
  DEM::ContactUpdate contacts("Hertz", {7e10, 0.2});
  d.timeStep = 1e-9; // the contact lasts about 4 us
  const Vector3d p0 = Momentum(d);
  bool touched = false;
  for (int s = 0; s < 200000 && !(touched && d.ContactCount() == 0); ++s) {
    d.Elements().force.Fill(0.);
    contacts.Apply(d);
    touched = touched || d.ContactCount() > 0;
    DEM::VelocityVerlet::IntegrateLinear(d);
  }
  ASSERT_TRUE(touched);
  EXPECT_EQ(d.Periodicity().WrapCount(0, d.Elements().position.x[0]), 1); // re-entered
  EXPECT_LT((Momentum(d) - p0).norm(), 1e-12 * p0.norm());
  EXPECT_NEAR(d.Elements().velocity.x[1], v, 1e-4 * v);
  EXPECT_NEAR(d.Elements().velocity.x[0], 0., 1e-4 * v);
}

TEST(Periodicity, UnusableBoxesAreRefused) {
  DiscreteDomain d = DisorderedCubicSample(3, 1);
  const auto refuses = [&](const PeriodicBox& box, const std::string& words) {
    try {
      d.SetPeriodicity(box);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const Util::Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_FALSE(d.Periodicity().Any()); // left as it was
  };
  refuses(Box("x", Vector3d::Zero(), Vector3d(-1., 0, 0)), "positive");
  refuses(Box("y", Vector3d::Zero(), Vector3d(0, 3 * R, 0)), "twice the longest bond");
  d.AddPlane(Vector3d::Zero(), Vector3d(0, 0, 1));
  refuses(Box("z", Vector3d::Zero(), Vector3d(0, 0, 1.)), "not periodic along z");
  d.SetPeriodicity(Box("xy", Vector3d::Zero(), Vector3d(1., 1., 0))); // a z wall is fine
  EXPECT_EQ(d.Periodicity().Axes(), "xy");
}

TEST(Periodicity, SavedAndLoadedWithTheDomain) {
  DiscreteDomain d = PeriodicCrystal(3);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("granoo_periodic_roundtrip_" + std::to_string(::getpid()) + ".gdd");
  DEM::DomainFile::Save(d, path.string());
  const DiscreteDomain back = DEM::DomainFile::Load(path.string());
  std::filesystem::remove(path);
  EXPECT_TRUE(back == d);
  EXPECT_EQ(back.Periodicity().Axes(), "xyz");
}

} // namespace
