// Shapes (thesis §2.4.1, Fig 2.8): volumes, areas, bounding boxes, Contains.
#include "GranOO/Geometrical/BoundingBox.hpp"
#include "GranOO/Geometrical/Box.hpp"
#include "GranOO/Geometrical/Cone.hpp"
#include "GranOO/Geometrical/Cylinder.hpp"
#include "GranOO/Geometrical/Disk.hpp"
#include "GranOO/Geometrical/Plane.hpp"
#include "GranOO/Geometrical/Rectangle.hpp"
#include "GranOO/Geometrical/Sphere.hpp"

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace Geom;
using GeomTest::kPi;

namespace {

void ExpectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

void ExpectBox(const BoundingBox& box, const Eigen::Vector3d& min, const Eigen::Vector3d& max,
               double tol) {
  ExpectNear(box.GetMin(), min, tol);
  ExpectNear(box.GetMax(), max, tol);
}

// A frame at `origin` rotated by `angle` about `axis`; the matching rotation matrix is
// Rodrigues(axis, angle).
Frame Placed(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis, double angle) {
  return Frame(Point(origin), Quaternion(Vector(axis), angle));
}

void ExpectRelative(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected));
}

} // namespace

TEST(Shapes, VolumesAndAreas) {
  const Frame f = Placed(Eigen::Vector3d(1., 2., 3.), Eigen::Vector3d(1., 1., 0.), 0.7);
  // Textbook formulas with the numbers substituted by hand; relative tolerance 1e-14.
  ExpectRelative(Sphere(f, 1.5).Volume(), 4.5 * kPi, 1e-14);    // 4/3 π 1.5³
  ExpectRelative(Box(f, 2., 3., 4.).Volume(), 24., 1e-14);       // lx ly lz
  ExpectRelative(Cylinder(f, 2., 3.).Volume(), 12. * kPi, 1e-14); // π 2² 3
  ExpectRelative(Cone(f, 3., 2.).Volume(), 6. * kPi, 1e-14);      // π 3² 2 / 3
  ExpectRelative(Rectangle(f, 2., 3.).Area(), 6., 1e-14);         // lx ly
  ExpectRelative(Disk(f, 2.).Area(), 4. * kPi, 1e-14);            // π 2²
  EXPECT_EQ(Plane(Point(), Vector(0., 0., 1.)).Area(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(Sphere(Point(1., 2., 3.), 1.).GetCenter(), Point(1., 2., 3.));
}

TEST(Shapes, BoundingBoxClass) {
  const BoundingBox a(Eigen::Vector3d(0., 0., 0.), Eigen::Vector3d(1., 2., 3.));
  EXPECT_TRUE(a.Contains(Eigen::Vector3d(1., 2., 3.))); // boundary
  EXPECT_FALSE(a.Contains(Eigen::Vector3d(1., 2., 3.5)));
  EXPECT_TRUE(a.Intersects(BoundingBox(Eigen::Vector3d(1., 0., 0.), Eigen::Vector3d(2., 1., 1.)))); // touching
  EXPECT_FALSE(a.Intersects(BoundingBox(Eigen::Vector3d(1.5, 0., 0.), Eigen::Vector3d(2., 1., 1.))));
  const BoundingBox m = a.Merge(BoundingBox(Eigen::Vector3d(-1., 5., 1.), Eigen::Vector3d(0., 6., 2.)));
  ExpectBox(m, Eigen::Vector3d(-1., 0., 0.), Eigen::Vector3d(1., 6., 3.), 0.);
  ExpectNear(a.GetCenter(), Eigen::Vector3d(0.5, 1., 1.5), 0.);
  ExpectNear(a.GetSize(), Eigen::Vector3d(1., 2., 3.), 0.);
  const Frame f(Point(1., 1., 1.), Quaternion());
  EXPECT_TRUE(a.Contains(Point(0., 1., 2., f))); // (1, 2, 3) in global
}

TEST(Shapes, AxisAlignedBoundingBoxesAreExact) {
  const Frame at(Point(1., 2., 3.), Quaternion());
  ExpectBox(Sphere(at, 0.5).GetBoundingBox(), Eigen::Vector3d(0.5, 1.5, 2.5), Eigen::Vector3d(1.5, 2.5, 3.5), 0.);
  ExpectBox(Box(at, 2., 4., 6.).GetBoundingBox(), Eigen::Vector3d(0., 0., 0.), Eigen::Vector3d(2., 4., 6.), 0.);
  // Cylinder axis = local x: half extents (L/2, R, R).
  ExpectBox(Cylinder(at, 1., 4.).GetBoundingBox(), Eigen::Vector3d(-1., 1., 2.), Eigen::Vector3d(3., 3., 4.), 0.);
  // Cone: base at the origin (plane x = 0), apex at x = h.
  ExpectBox(Cone(at, 1., 3.).GetBoundingBox(), Eigen::Vector3d(1., 1., 2.), Eigen::Vector3d(4., 3., 4.), 0.);
  ExpectBox(Rectangle(at, 2., 4.).GetBoundingBox(), Eigen::Vector3d(0., 0., 3.), Eigen::Vector3d(2., 4., 3.), 0.);
  ExpectBox(Disk(at, 1.).GetBoundingBox(), Eigen::Vector3d(0., 1., 3.), Eigen::Vector3d(2., 3., 3.), 0.);
  // A plane normal to z is flat in z and infinite in x and y; an oblique one is infinite.
  const double inf = std::numeric_limits<double>::infinity();
  const BoundingBox flat = Plane(Point(0., 0., 5.), Vector(0., 0., -2.)).GetBoundingBox();
  EXPECT_EQ(flat.GetMin(), Eigen::Vector3d(-inf, -inf, 5.));
  EXPECT_EQ(flat.GetMax(), Eigen::Vector3d(inf, inf, 5.));
  const BoundingBox oblique = Plane(Point(0., 0., 5.), Vector(0., 1., 1.)).GetBoundingBox();
  EXPECT_EQ(oblique.GetMin(), Eigen::Vector3d::Constant(-inf));
  EXPECT_EQ(oblique.GetMax(), Eigen::Vector3d::Constant(inf));
}

TEST(Shapes, RotatedBoxBoundingBoxFromItsCorners) {
  GeomTest::Random rnd(21);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d c = rnd.Vector(-5., 5.), axis = rnd.Axis(), h(0.5, 1.5, 2.5);
    const double angle = rnd.Uniform(-kPi, kPi);
    const Box box(Placed(c, axis, angle), 2. * h.x(), 2. * h.y(), 2. * h.z());
    // Reference: min and max over the 8 corners c + R (±hx, ±hy, ±hz), R by Rodrigues.
    const Eigen::Matrix3d R = GeomTest::Rodrigues(axis, angle);
    Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300), max = -min;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d s((k & 1) ? 1. : -1., (k & 2) ? 1. : -1., (k & 4) ? 1. : -1.);
      const Eigen::Vector3d corner = c + R * s.cwiseProduct(h);
      min = min.cwiseMin(corner);
      max = max.cwiseMax(corner);
    }
    ExpectBox(box.GetBoundingBox(), min, max, 1e-14);
  }
  // By hand: a cube of side 2 turned by 45° about z spans ±sqrt(2) in x and y.
  const Box cube(Placed(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), kPi / 4.), 2., 2., 2.);
  ExpectBox(cube.GetBoundingBox(), Eigen::Vector3d(-std::sqrt(2.), -std::sqrt(2.), -1.),
            Eigen::Vector3d(std::sqrt(2.), std::sqrt(2.), 1.), 1e-15);
}

TEST(Shapes, RotatedCylinderBoundingBox) {
  // A quarter turn about z puts the axis along y: half extents (R, L/2, R), by hand.
  const Cylinder c(Placed(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), kPi / 2.), 1., 4.);
  ExpectBox(c.GetBoundingBox(), Eigen::Vector3d(-1., -2., -1.), Eigen::Vector3d(1., 2., 1.), 1e-15);
  GeomTest::Random rnd(22);
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector3d o = rnd.Vector(-5., 5.), axis = rnd.Axis();
    const double angle = rnd.Uniform(-kPi, kPi), R = 0.7, L = 3.;
    const Cylinder cyl(Placed(o, axis, angle), R, L);
    const BoundingBox box = cyl.GetBoundingBox();
    // Reference 1, analytic: the cylinder axis a = R(axis, angle) e_x (Rodrigues) and
    // half_i = |a_i| L/2 + R sqrt(1 - a_i²).
    const Eigen::Matrix3d rot = GeomTest::Rodrigues(axis, angle);
    const Eigen::Vector3d a = rot.col(0);
    Eigen::Vector3d half;
    for (int i = 0; i < 3; ++i) half[i] = std::abs(a[i]) * L / 2. + R * std::sqrt(1. - a[i] * a[i]);
    ExpectBox(box, o - half, o + half, 1e-14);
    // Reference 2, sampling: the extreme points lie on the two rims; with N samples per rim the
    // sampled extent is short of the true one by at most R (1 - cos(π/N)) < 1e-6 for N = 4000.
    Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300), max = -min;
    const int N = 4000;
    for (int k = 0; k < N; ++k) {
      const double phi = 2. * kPi * k / N;
      for (double x : {-L / 2., L / 2.}) {
        const Eigen::Vector3d p = o + rot * Eigen::Vector3d(x, R * std::cos(phi), R * std::sin(phi));
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
      }
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(box.GetMin()[i], min[i] + 1e-14);
      EXPECT_GE(box.GetMax()[i], max[i] - 1e-14);
      EXPECT_NEAR(box.GetMin()[i], min[i], 1e-6);
      EXPECT_NEAR(box.GetMax()[i], max[i], 1e-6);
    }
  }
}

TEST(Shapes, RotatedConeDiskRectangleBoundingBoxes) {
  // Reference: sampling of the boundary curves (rims, apex, corners) as above.
  GeomTest::Random rnd(23);
  const int N = 4000;
  for (int n = 0; n < 20; ++n) {
    const Eigen::Vector3d o = rnd.Vector(-5., 5.), axis = rnd.Axis();
    const double angle = rnd.Uniform(-kPi, kPi);
    const Eigen::Matrix3d rot = GeomTest::Rodrigues(axis, angle);
    const Frame f = Placed(o, axis, angle);
    const Cone cone(f, 0.8, 2.);
    const Disk disk(f, 0.8);
    Eigen::Vector3d coneMin = o + rot.col(0) * 2., coneMax = coneMin; // apex
    Eigen::Vector3d diskMin = Eigen::Vector3d::Constant(1e300), diskMax = -diskMin;
    for (int k = 0; k < N; ++k) {
      const double phi = 2. * kPi * k / N;
      const Eigen::Vector3d rimCone = o + rot * Eigen::Vector3d(0., 0.8 * std::cos(phi), 0.8 * std::sin(phi));
      const Eigen::Vector3d rimDisk = o + rot * Eigen::Vector3d(0.8 * std::cos(phi), 0.8 * std::sin(phi), 0.);
      coneMin = coneMin.cwiseMin(rimCone);
      coneMax = coneMax.cwiseMax(rimCone);
      diskMin = diskMin.cwiseMin(rimDisk);
      diskMax = diskMax.cwiseMax(rimDisk);
    }
    ExpectBox(cone.GetBoundingBox(), coneMin, coneMax, 1e-6);
    ExpectBox(disk.GetBoundingBox(), diskMin, diskMax, 1e-6);
    // Rectangle: exact from its 4 corners.
    const Rectangle rect(f, 1., 3.);
    Eigen::Vector3d rMin = Eigen::Vector3d::Constant(1e300), rMax = -rMin;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = o + rot * Eigen::Vector3d((k & 1) ? 0.5 : -0.5, (k & 2) ? 1.5 : -1.5, 0.);
      rMin = rMin.cwiseMin(p);
      rMax = rMax.cwiseMax(p);
    }
    ExpectBox(rect.GetBoundingBox(), rMin, rMax, 1e-14);
  }
}

TEST(Shapes, SphereContains) {
  const Sphere s(Point(1., 2., 3.), 2.);
  EXPECT_TRUE(s.Contains(Point(1., 2., 3.)));
  EXPECT_TRUE(s.Contains(Point(3., 2., 3.)));  // on the surface
  EXPECT_TRUE(s.Contains(Point(1., 2., 1.)));  // on the surface
  EXPECT_FALSE(s.Contains(Point(3.001, 2., 3.)));
  EXPECT_FALSE(s.Contains(Point(2.5, 3.5, 3.))); // sqrt(1.5² + 1.5²) = 2.12 > 2
  // A point given in another frame: (1, 0, 0) in a frame at (1, 2, 3) is inside.
  const Frame f(Point(1., 2., 3.), Quaternion(Vector(1., 2., 3.), 1.));
  EXPECT_TRUE(s.Contains(Point(1., 0., 0., f)));
  EXPECT_FALSE(s.Contains(Point(2.1, 0., 0., f)));
}

TEST(Shapes, BoxContains) {
  const Box b(Frame(Point(1., 1., 1.), Quaternion()), 2., 4., 6.);
  EXPECT_TRUE(b.Contains(Point(1., 1., 1.)));
  EXPECT_TRUE(b.Contains(Point(2., 3., 4.)));  // corner
  EXPECT_TRUE(b.Contains(Point(0., -1., -2.))); // opposite corner
  EXPECT_FALSE(b.Contains(Point(2.01, 1., 1.)));
  // Rotated by a quarter turn about z: its 4-long edge now lies along x.
  const Box r(Placed(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), kPi / 2.), 2., 4., 6.);
  EXPECT_TRUE(r.Contains(Point(1.9, 0.9, 2.9)));
  EXPECT_FALSE(r.Contains(Point(0.9, 1.9, 2.9)));
}

TEST(Shapes, CylinderContains) {
  const Cylinder c(Frame(Point(0., 0., 0.), Quaternion()), 2., 6.); // axis x, -3 <= x <= 3
  EXPECT_TRUE(c.Contains(Point(0., 0., 0.)));
  EXPECT_TRUE(c.Contains(Point(3., 0., 0.)));  // cap centre
  EXPECT_TRUE(c.Contains(Point(-3., 0., 2.))); // rim
  EXPECT_TRUE(c.Contains(Point(1., 1.2, 1.6))); // lateral surface: 1.2² + 1.6² = 4
  EXPECT_FALSE(c.Contains(Point(3.01, 0., 0.)));
  EXPECT_FALSE(c.Contains(Point(0., 2.01, 0.)));
}

TEST(Shapes, ConeContains) {
  const Cone c(Frame(Point(0., 0., 0.), Quaternion()), 2., 4.); // base x = 0, apex (4, 0, 0)
  EXPECT_TRUE(c.Contains(Point(4., 0., 0.)));   // apex
  EXPECT_TRUE(c.Contains(Point(0., 0., 2.)));   // base rim
  EXPECT_TRUE(c.Contains(Point(2., 1., 0.)));   // lateral surface: r(2) = 2 (4 - 2)/4 = 1
  EXPECT_FALSE(c.Contains(Point(2., 1.01, 0.)));
  EXPECT_FALSE(c.Contains(Point(-0.01, 0., 0.)));
  EXPECT_FALSE(c.Contains(Point(4.01, 0., 0.)));
  EXPECT_EQ(c.GetApex(), Point(4., 0., 0.));
}

TEST(Shapes, SurfacesContain) {
  const Rectangle r(Frame(Point(0., 0., 1.), Quaternion()), 2., 4.);
  EXPECT_TRUE(r.Contains(Point(1., 2., 1.)));  // corner
  EXPECT_TRUE(r.Contains(Point(0.5, -1., 1.)));
  EXPECT_FALSE(r.Contains(Point(0.5, -1., 1.001)));
  EXPECT_FALSE(r.Contains(Point(1.001, 0., 1.)));
  const Disk d(Frame(Point(0., 0., 1.), Quaternion()), 5.);
  EXPECT_TRUE(d.Contains(Point(3., 4., 1.))); // rim
  EXPECT_FALSE(d.Contains(Point(3., 4.01, 1.)));
  EXPECT_FALSE(d.Contains(Point(0., 0., 1.1)));
  // A rotated disk: the rounding of the change of frame is absorbed by the tolerance.
  const Frame tilted = Placed(Eigen::Vector3d(1., 2., 3.), Eigen::Vector3d(1., 1., 1.), 1.);
  const Disk t(tilted, 1.);
  EXPECT_TRUE(t.Contains(Point(Point(0.3, 0.4, 0., tilted), Frame::Global())));
  EXPECT_FALSE(t.Contains(Point(Point(0.3, 0.4, 1e-6, tilted), Frame::Global())));
  Disk loose(tilted, 1.);
  loose.SetTolerance(1e-5);
  EXPECT_TRUE(loose.Contains(Point(Point(0.3, 0.4, 1e-6, tilted), Frame::Global())));

  const Plane p(Point(0., 0., 2.), Vector(0., 0., 3.));
  EXPECT_TRUE(p.Contains(Point(100., -7., 2.)));
  EXPECT_FALSE(p.Contains(Point(0., 0., 2.1)));
  EXPECT_EQ(p.SignedDistance(Point(5., 5., 7.)), 5.);
  EXPECT_EQ(p.SignedDistance(Point(5., 5., -1.)), -3.);
  EXPECT_EQ(p.Project(Point(5., 6., 7.)), Point(5., 6., 2.));
  EXPECT_EQ(p.GetNormal(), Vector(0., 0., 1.));
  // The plane's frame has its z axis along the normal.
  const Plane q(Point(1., 1., 1.), Vector(1., 1., 0.));
  ExpectNear(q.GetFrame().GetZAxis().GetEigen(), Eigen::Vector3d(1., 1., 0.) / std::sqrt(2.), 1e-15);
  // Rotating the plane rotates the normal: a quarter turn about x takes z to -y.
  Plane rotated(Point(), Vector(0., 0., 1.));
  rotated.SetOrientation(Quaternion(Vector(1., 0., 0.), kPi / 2.));
  ExpectNear(rotated.GetNormal().GetEigen(), Eigen::Vector3d(0., -1., 0.), 1e-15);
  rotated.SetOrigin(Point(0., 3., 0.));
  EXPECT_NEAR(rotated.SignedDistance(Point(0., 0., 0.)), 3., 1e-15);
}
