// Intersection tests (thesis §2.4.1). Touching counts as intersecting.
#include "GranOO/Geometrical/Cone.hpp"
#include "GranOO/Geometrical/Intersection.hpp"
#include "GranOO/Util/Error.hpp"

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace Geom;
using GeomTest::kPi;

namespace {

const Frame& AtOrigin() {
  static const Frame f(Point(0., 0., 0.), Quaternion());
  return f;
}

Frame Translated(double x, double y, double z) { return Frame(Point(x, y, z), Quaternion()); }

Frame Placed(const Eigen::Vector3d& origin, const Quaternion& q) { return Frame(Point(origin), q); }

} // namespace

TEST(Intersection, SphereSphere) {
  const Sphere a(Point(0., 0., 0.), 1.);
  // Exact tangency: distances 3 = 1 + 2 and 5 = 2 + 3 (3-4-5) are exactly representable.
  EXPECT_TRUE(Intersection::SphereSphere(a, Sphere(Point(3., 0., 0.), 2.)));
  EXPECT_TRUE(Intersection::SphereSphere(Sphere(Point(0., 0., 0.), 2.), Sphere(Point(3., 4., 0.), 3.)));
  EXPECT_TRUE(Intersection::SphereSphere(a, Sphere(Point(2.9, 0., 0.), 2.)));       // overlapping
  EXPECT_TRUE(Intersection::SphereSphere(a, Sphere(Point(0.1, 0., 0.), 0.2)));      // inside
  EXPECT_FALSE(Intersection::SphereSphere(a, Sphere(Point(3.000001, 0., 0.), 2.))); // separated
  EXPECT_FALSE(Intersection::SphereSphere(Sphere(Point(0., 0., 0.), 2.), Sphere(Point(3., 4., 0.), 2.999999)));
}

TEST(Intersection, SphereAxisAlignedBox) {
  const Box box(AtOrigin(), 2., 4., 6.); // half sizes (1, 2, 3)
  // Face, edge and vertex tangency with exact data: distances 2, 5 (3-4-5) and 7 (2-3-6-7).
  EXPECT_TRUE(Intersection::SphereBox(Sphere(Point(3., 0., 0.), 2.), box));
  EXPECT_FALSE(Intersection::SphereBox(Sphere(Point(3., 0., 0.), 1.999999), box));
  EXPECT_TRUE(Intersection::SphereBox(Sphere(Point(4., 6., 0.), 5.), box));
  EXPECT_FALSE(Intersection::SphereBox(Sphere(Point(4., 6., 0.), 4.999999), box));
  EXPECT_TRUE(Intersection::SphereBox(Sphere(Point(3., 5., 9.), 7.), box));
  EXPECT_FALSE(Intersection::SphereBox(Sphere(Point(3., 5., 9.), 6.999999), box));
  // Overlapping, and a small sphere deep inside.
  EXPECT_TRUE(Intersection::SphereBox(Sphere(Point(1.5, 0., 0.), 1.), box));
  EXPECT_TRUE(Intersection::SphereBox(Sphere(Point(0.2, 0.3, -0.4), 0.01), box));
  // Within the box's bounding slab in x but beyond the edge: the corner region matters.
  EXPECT_FALSE(Intersection::SphereBox(Sphere(Point(1.8, 2.8, 0.), 1.), box)); // sqrt(0.64+0.64) > 1
}

TEST(Intersection, SphereRotatedBox) {
  // A cube of side 2 turned by 45° about z: its +x extreme is the vertical edge at x = sqrt(2).
  const Box box(Placed(Eigen::Vector3d(1., 1., 1.), Quaternion(Vector(0., 0., 1.), kPi / 4.)), 2., 2., 2.);
  const double e = std::sqrt(2.);
  EXPECT_TRUE(Intersection::SphereBox(Sphere(Point(1. + e + 1. - 1e-9, 1., 1.), 1.), box));
  EXPECT_FALSE(Intersection::SphereBox(Sphere(Point(1. + e + 1. + 1e-9, 1., 1.), 1.), box));
  // Towards the face normal (1, 1, 0)/sqrt(2) the box extends only 1.
  const Eigen::Vector3d n = Eigen::Vector3d(1., 1., 0.) / e;
  const Eigen::Vector3d c = Eigen::Vector3d(1., 1., 1.) + n * 1.5;
  EXPECT_TRUE(Intersection::SphereBox(Sphere(Point(c), 0.5 + 1e-9), box));
  EXPECT_FALSE(Intersection::SphereBox(Sphere(Point(c), 0.5 - 1e-9), box));
}

TEST(Intersection, SpherePlane) {
  const Plane p(Point(0., 0., 2.), Vector(0., 0., 1.));
  EXPECT_TRUE(Intersection::SpherePlane(Sphere(Point(7., -3., 5.), 3.), p));   // tangent above
  EXPECT_TRUE(Intersection::SpherePlane(Sphere(Point(7., -3., -1.), 3.), p));  // tangent below
  EXPECT_FALSE(Intersection::SpherePlane(Sphere(Point(7., -3., 5.), 2.999999), p));
  EXPECT_TRUE(Intersection::SpherePlane(Sphere(Point(0., 0., 2.5), 1.), p));   // cut
  // Oblique plane through (1, 1, 1) with normal (3, 4, 0)/5: the centre is 5 away along it.
  const Plane q(Point(1., 1., 1.), Vector(3., 4., 0.));
  const Point c(4., 5., -8.); // (1, 1, 1) + (3, 4, 0) + (0, 0, -9)
  EXPECT_TRUE(Intersection::SpherePlane(Sphere(c, 5. + 1e-12), q));
  EXPECT_FALSE(Intersection::SpherePlane(Sphere(c, 5. - 1e-12), q));
}

TEST(Intersection, SphereCylinder) {
  const Cylinder cyl(AtOrigin(), 2., 6.); // axis x, R = 2, -3 <= x <= 3
  // Lateral, cap and rim tangency with exact data (rim: 3-4-5 from the rim point (3, 2, 0)).
  EXPECT_TRUE(Intersection::SphereCylinder(Sphere(Point(0., 3., 0.), 1.), cyl));
  EXPECT_FALSE(Intersection::SphereCylinder(Sphere(Point(0., 3., 0.), 0.999999), cyl));
  EXPECT_TRUE(Intersection::SphereCylinder(Sphere(Point(4., 0., 0.), 1.), cyl));
  EXPECT_FALSE(Intersection::SphereCylinder(Sphere(Point(4., 0., 0.), 0.999999), cyl));
  EXPECT_TRUE(Intersection::SphereCylinder(Sphere(Point(6., 6., 0.), 5.), cyl));
  EXPECT_FALSE(Intersection::SphereCylinder(Sphere(Point(6., 6., 0.), 4.999999), cyl));
  // Overlapping and inside.
  EXPECT_TRUE(Intersection::SphereCylinder(Sphere(Point(2., 0., 2.5), 1.), cyl));
  EXPECT_TRUE(Intersection::SphereCylinder(Sphere(Point(0.5, 0.5, 0.5), 0.1), cyl));
  // Near the rim, a capsule (segment + radius) would say "intersecting" (distance to the axis
  // segment's end 2.55 - 2 = 0.55 < 0.6); the solid cylinder's rim point (3, 2, 0) is
  // sqrt(0.5) = 0.707 away, so no.
  EXPECT_FALSE(Intersection::SphereCylinder(Sphere(Point(3.5, 2.5, 0.), 0.6), cyl));
  EXPECT_TRUE(Intersection::SphereCylinder(Sphere(Point(3.5, 2.5, 0.), 0.71), cyl));
  // Oriented cylinder: axis along z after a quarter turn about y, centred at (1, 2, 3).
  const Cylinder up(Placed(Eigen::Vector3d(1., 2., 3.), Quaternion(Vector(0., 1., 0.), -kPi / 2.)), 2., 6.);
  ASSERT_NEAR(up.GetAxis().Z(), 1., 1e-15);
  EXPECT_TRUE(Intersection::SphereCylinder(Sphere(Point(1., 2., 6. + 1. - 1e-9), 1.), up));  // top cap
  EXPECT_FALSE(Intersection::SphereCylinder(Sphere(Point(1., 2., 6. + 1. + 1e-9), 1.), up));
  EXPECT_TRUE(Intersection::SphereCylinder(Sphere(Point(1., 5. - 1e-9, 3.), 1.), up));      // side
  EXPECT_FALSE(Intersection::SphereCylinder(Sphere(Point(1., 5. + 1e-9, 3.), 1.), up));
}

TEST(Intersection, AxisAlignedBoxes) {
  const Box a(AtOrigin(), 2., 2., 2.);
  // Face, edge and vertex contact with exact data.
  EXPECT_TRUE(Intersection::BoxBox(a, Box(Translated(2., 0., 0.), 2., 2., 2.)));
  EXPECT_TRUE(Intersection::BoxBox(a, Box(Translated(2., 2., 0.), 2., 2., 2.)));
  EXPECT_TRUE(Intersection::BoxBox(a, Box(Translated(2., 2., 2.), 2., 2., 2.)));
  EXPECT_TRUE(Intersection::BoxBox(a, Box(Translated(1.5, 4., 0.), 1., 6., 0.5))); // different sizes
  EXPECT_FALSE(Intersection::BoxBox(a, Box(Translated(2.000001, 0., 0.), 2., 2., 2.)));
  EXPECT_FALSE(Intersection::BoxBox(a, Box(Translated(2., 2., 2.000001), 2., 2., 2.)));
  EXPECT_TRUE(Intersection::BoxBox(a, Box(Translated(0.5, 0.5, 0.5), 0.1, 0.1, 0.1))); // inside
  EXPECT_TRUE(Intersection::BoxBox(a, a));
  // Same orientation, far apart along a diagonal: all cross axes are degenerate (zero).
  EXPECT_FALSE(Intersection::BoxBox(a, Box(Translated(2.5, 2.5, 0.), 2., 2., 2.)));
}

TEST(Intersection, RotatedBoxesFaceAndParallelEdges) {
  const Box a(AtOrigin(), 2., 2., 2.);
  const double e = std::sqrt(2.);
  const Quaternion z45(Vector(0., 0., 1.), kPi / 4.);
  // B turned 45° about z presents its vertical edge to A's +x face: contact at x = 1 + sqrt(2).
  EXPECT_TRUE(Intersection::BoxBox(a, Box(Placed(Eigen::Vector3d(1. + e - 1e-9, 0., 0.), z45), 2., 2., 2.)));
  EXPECT_FALSE(Intersection::BoxBox(a, Box(Placed(Eigen::Vector3d(1. + e + 1e-9, 0., 0.), z45), 2., 2., 2.)));
  // Along the diagonal d = (1, 1, 0)/sqrt(2): A's vertical edge (1, 1, z) meets B's face; A
  // extends sqrt(2) along d and B extends 1, so contact at |c| = 1 + sqrt(2). The vertical edges
  // of A and B are parallel (degenerate cross products).
  const Eigen::Vector3d d = Eigen::Vector3d(1., 1., 0.) / e;
  EXPECT_TRUE(Intersection::BoxBox(a, Box(Placed(d * (1. + e - 1e-9), z45), 2., 2., 2.)));
  EXPECT_FALSE(Intersection::BoxBox(a, Box(Placed(d * (1. + e + 1e-9), z45), 2., 2., 2.)));
  // Nearly identical orientations (rounding-level cross products) of overlapping boxes.
  const Quaternion tiny(Vector(1., 2., 3.), 1e-12);
  EXPECT_TRUE(Intersection::BoxBox(a, Box(Placed(Eigen::Vector3d(1.9, 1.9, 1.9), tiny), 2., 2., 2.)));
  EXPECT_FALSE(Intersection::BoxBox(a, Box(Placed(Eigen::Vector3d(2.1, 1.9, 1.9), tiny), 2., 2., 2.)));
}

TEST(Intersection, RotatedBoxesEdgeEdge) {
  // B = cube of side 2 turned 45° about z, then 45° about its own y axis. Its y edge direction is
  // (-1, 1, 0)/sqrt(2) and, towards -d with d = (1, 1, 0)/sqrt(2), it presents the edge through
  // c - (1, 1, 0). A's nearest feature is its vertical edge through (1, 1, 0). Both extend
  // sqrt(2) along d, so with c = (2 + δ, 2 + δ, 0) the boxes touch at δ = 0; only the cross axis
  // z ∧ (-1, 1, 0) ∥ d separates them for δ > 0 (every face axis overlaps: worked out by hand).
  const Box a(AtOrigin(), 2., 2., 2.);
  const Quaternion q = Quaternion(Vector(0., 0., 1.), kPi / 4.) * Quaternion(Vector(0., 1., 0.), kPi / 4.);
  for (double delta : {1e-9, 1e-6, 0.1}) {
    EXPECT_FALSE(Intersection::BoxBox(a, Box(Placed(Eigen::Vector3d(2. + delta, 2. + delta, 0.), q), 2., 2., 2.)))
        << delta;
    EXPECT_TRUE(Intersection::BoxBox(a, Box(Placed(Eigen::Vector3d(2. - delta, 2. - delta, 0.), q), 2., 2., 2.)))
        << delta;
    // Symmetric roles.
    EXPECT_FALSE(Intersection::BoxBox(Box(Placed(Eigen::Vector3d(2. + delta, 2. + delta, 0.), q), 2., 2., 2.), a));
  }
}

namespace {

// Independent reference for two boxes: they intersect iff an edge of one meets the other solid
// box (the intersection of two convex polyhedra, when not empty, has a vertex, which is a vertex
// of one box inside the other or an edge of one crossing a face of the other). Segment/box by
// slab clipping in the box's local coordinates, with the rotation built by Rodrigues.
struct RefBox {
  Eigen::Vector3d c, h;
  Eigen::Matrix3d R; // columns: local axes in global
};

bool SegmentMeetsBox(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const RefBox& b) {
  const Eigen::Vector3d a = b.R.transpose() * (p0 - b.c);
  const Eigen::Vector3d d = b.R.transpose() * (p1 - p0);
  double lo = 0., hi = 1.;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-300) {
      if (std::abs(a[i]) > b.h[i]) return false;
      continue;
    }
    double t1 = (-b.h[i] - a[i]) / d[i], t2 = (b.h[i] - a[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
    if (lo > hi) return false;
  }
  return true;
}

bool AnyEdgeMeets(const RefBox& from, const RefBox& to) {
  for (int k = 0; k < 8; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      if (k & (1 << axis)) continue; // each edge once: from the corner with -h along `axis`
      Eigen::Vector3d s((k & 1) ? 1. : -1., (k & 2) ? 1. : -1., (k & 4) ? 1. : -1.);
      const Eigen::Vector3d p0 = from.c + from.R * s.cwiseProduct(from.h);
      s[axis] = 1.;
      const Eigen::Vector3d p1 = from.c + from.R * s.cwiseProduct(from.h);
      if (SegmentMeetsBox(p0, p1, to)) return true;
    }
  }
  return false;
}

} // namespace

TEST(Intersection, RandomBoxPairsAgainstEdgeClipping) {
  GeomTest::Random rnd(31);
  int intersecting = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    RefBox ra, rb;
    Eigen::Vector3d axisA = rnd.Axis(), axisB = rnd.Axis();
    const double angA = rnd.Uniform(-kPi, kPi), angB = rnd.Uniform(-kPi, kPi);
    ra.c = rnd.Vector(-1., 1.);
    rb.c = rnd.Vector(-2.5, 2.5);
    ra.h = Eigen::Vector3d(rnd.Uniform(0.1, 1.5), rnd.Uniform(0.1, 1.5), rnd.Uniform(0.1, 1.5));
    rb.h = Eigen::Vector3d(rnd.Uniform(0.1, 1.5), rnd.Uniform(0.1, 1.5), rnd.Uniform(0.1, 1.5));
    ra.R = GeomTest::Rodrigues(axisA, angA);
    rb.R = GeomTest::Rodrigues(axisB, angB);
    const Box a(Placed(ra.c, Quaternion(Vector(axisA), angA)), 2. * ra.h.x(), 2. * ra.h.y(), 2. * ra.h.z());
    const Box b(Placed(rb.c, Quaternion(Vector(axisB), angB)), 2. * rb.h.x(), 2. * rb.h.y(), 2. * rb.h.z());
    const bool expected = AnyEdgeMeets(ra, rb) || AnyEdgeMeets(rb, ra);
    intersecting += expected;
    EXPECT_EQ(Intersection::BoxBox(a, b), expected) << "pair " << k;
    EXPECT_EQ(Intersection::BoxBox(b, a), expected) << "pair " << k;
  }
  // Both outcomes are well represented.
  EXPECT_GT(intersecting, n / 5);
  EXPECT_LT(intersecting, 4 * n / 5);
}

TEST(Intersection, DispatchOnDynamicTypes) {
  const Sphere s(Point(3., 0., 0.), 2.);
  const Box b(AtOrigin(), 2., 2., 2.);
  const Plane p(Point(0., 0., 5.), Vector(0., 0., 1.)); // 5 from the sphere's centre
  const Cylinder c(AtOrigin(), 1., 2.);
  const Shape& ss = s;
  const Shape& bs = b;
  EXPECT_TRUE(Intersection::Intersects(ss, bs));
  EXPECT_TRUE(Intersection::Intersects(bs, ss));
  EXPECT_TRUE(Intersection::Intersects(ss, Sphere(Point(0., 0., 0.), 1.)));
  EXPECT_FALSE(Intersection::Intersects(p, s));
  EXPECT_TRUE(Intersection::Intersects(c, s));
  EXPECT_TRUE(Intersection::Intersects(b, Box(Translated(1., 1., 1.), 1., 1., 1.)));
  const Cone cone(AtOrigin(), 1., 1.);
  EXPECT_THROW(Intersection::Intersects(cone, s), Util::Error);
  try {
    Intersection::Intersects(cone, s);
  } catch (const Util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no intersection test between a Cone and a Sphere"), std::string::npos);
  }
}
