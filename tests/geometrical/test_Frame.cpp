// Frames and changes of frame (thesis §2.4.1).
#include "GranOO/Geometrical/Frame.hpp"
#include "GranOO/Geometrical/Point.hpp"
#include "GranOO/Geometrical/Quaternion.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using Geom::Frame;
using Geom::Point;
using Geom::Quaternion;
using Geom::Vector;
using GeomTest::kPi;

namespace {

void ExpectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

} // namespace

TEST(Frame, GlobalFrame) {
  const Frame& f0 = Frame::Global();
  EXPECT_TRUE(f0.IsGlobal());
  EXPECT_EQ(&f0, &Frame::Global());
  EXPECT_EQ(f0.GetOrigin(), Point(0., 0., 0.));
  EXPECT_EQ(f0.GetXAxis(), Vector(1., 0., 0.));
  EXPECT_EQ(f0.GetYAxis(), Vector(0., 1., 0.));
  EXPECT_EQ(f0.GetZAxis(), Vector(0., 0., 1.));
  // A default frame has the global placement but is a distinct frame.
  const Frame f;
  EXPECT_FALSE(f.IsGlobal());
  EXPECT_EQ(f.GetOriginEigen(), Eigen::Vector3d::Zero());
  const Frame copy = f0;
  EXPECT_FALSE(copy.IsGlobal());
}

TEST(Frame, SpecExampleCompilesAndGivesTheExpectedCoordinates) {
  // The example code of thesis §2.4.1, in our spelling.
  const Frame& f0 = Frame::Global();
  Point p1(1., 1., 1.);
  Vector v0(1., 1., 1.);
  Quaternion q1(v0, 3.14 / 2.);
  Frame f1(p1, q1);
  Vector v1(0., 0., 0., f1);
  Point p2(0., 0., 0., f1);
  Vector v2(v1, f0);
  Point p3(p2, f0);
  // The null vector stays null in any frame; the origin of f1 is p1 = (1, 1, 1).
  EXPECT_TRUE(v2.IsNull());
  EXPECT_EQ(&v2.GetFrame(), &f0);
  EXPECT_EQ(p3, Point(1., 1., 1.));

  // Non-trivial vector: (1, 0, 0) in f1 is the global x axis rotated by 3.14/2 about
  // (1,1,1)/sqrt(3), computed with Rodrigues' formula (independent of the library).
  const Vector v3(Vector(1., 0., 0., f1), f0);
  ExpectNear(v3.GetEigen(),
             GeomTest::RodriguesRotate(Eigen::Vector3d(1., 1., 1.), 3.14 / 2., Eigen::Vector3d::UnitX()),
             1e-15);
  // And a point: origin translation added.
  const Point p4(Point(1., 0., 0., f1), f0);
  ExpectNear(p4.GetEigen(), Eigen::Vector3d(1., 1., 1.) + v3.GetEigen(), 1e-15);
}

TEST(Frame, ThirdOfATurnAboutTheDiagonalPermutesTheAxes) {
  // By hand: the rotation of 2π/3 about (1,1,1)/sqrt(3) maps x -> y -> z -> x.
  const Frame f(Point(1., 1., 1.), Quaternion(Vector(1., 1., 1.), 2. * kPi / 3.));
  ExpectNear(f.GetXAxis().GetEigen(), Eigen::Vector3d(0., 1., 0.), 1e-15);
  ExpectNear(f.GetYAxis().GetEigen(), Eigen::Vector3d(0., 0., 1.), 1e-15);
  ExpectNear(f.GetZAxis().GetEigen(), Eigen::Vector3d(1., 0., 0.), 1e-15);
  // Vector (1, 2, 3) in f = 1 y + 2 z + 3 x = (3, 1, 2) in global.
  ExpectNear(Vector(Vector(1., 2., 3., f), Frame::Global()).GetEigen(), Eigen::Vector3d(3., 1., 2.),
             1e-15);
  // Point (1, 2, 3) in f = origin (1,1,1) + (3, 1, 2) = (4, 2, 3).
  ExpectNear(Point(Point(1., 2., 3., f), Frame::Global()).GetEigen(), Eigen::Vector3d(4., 2., 3.),
             1e-15);
  // And back: global (4, 2, 3) is (1, 2, 3) in f.
  ExpectNear(Point(Point(4., 2., 3.), f).GetEigen(), Eigen::Vector3d(1., 2., 3.), 1e-15);
}

TEST(Frame, RoundTripsGlobalToFrameToGlobal) {
  GeomTest::Random rnd(7);
  for (int n = 0; n < 500; ++n) {
    const Frame f1(Point(rnd.Vector(-10., 10.)), Quaternion(Vector(rnd.Axis()), rnd.Uniform(-4., 4.)));
    const Frame f2(Point(rnd.Vector(-10., 10.)), Quaternion(Vector(rnd.Axis()), rnd.Uniform(-4., 4.)));
    const Vector v(rnd.Vector(-5., 5.));
    const Point p(rnd.Vector(-5., 5.));
    // Reference: the identity map; tolerance: a few ulps of the magnitudes involved (|p| <= 9,
    // origins <= 18, two rotations and translations each way).
    ExpectNear(Vector(Vector(v, f1), Frame::Global()).GetEigen(), v.GetEigen(), 1e-14);
    ExpectNear(Point(Point(p, f1), Frame::Global()).GetEigen(), p.GetEigen(), 1e-13);
    // Frame to frame directly, and through the global frame, agree.
    const Vector v12(Vector(v, f1), f2);
    const Vector v12g(Vector(Vector(Vector(v, f1), Frame::Global()), f2));
    ExpectNear(v12.GetEigen(), Vector(v, f2).GetEigen(), 1e-13);
    ExpectNear(v12g.GetEigen(), v12.GetEigen(), 1e-13);
    const Point p12(Point(p, f1), f2);
    ExpectNear(Point(p12, Frame::Global()).GetEigen(), p.GetEigen(), 1e-13);
    EXPECT_EQ(&v12.GetFrame(), &f2);
    // Norms and distances are frame invariant.
    EXPECT_NEAR(Vector(v, f1).GetNorm(), v.GetNorm(), 1e-14);
    EXPECT_NEAR(Geom::Distance(Point(p, f1), Point(Point(0., 0., 0.), f1)), p.GetEigen().norm(), 1e-13);
  }
}

TEST(Frame, ConversionToTheSameFrameIsACopy) {
  const Frame f(Point(1., 2., 3.), Quaternion(Vector(0., 0., 1.), 0.3));
  const Vector v(0.1, 0.2, 0.3, f);
  EXPECT_EQ(Vector(v, f), v);
  const Point p(0.1, 0.2, 0.3, f);
  EXPECT_EQ(Point(p, f), p);
}

TEST(Frame, ConstructionFromCoordinatesOfAnotherFrame) {
  // f2 is given in f1: origin (1, 0, 0) of f1 and a quarter turn about z of f1.
  const Frame f1(Point(0., 0., 5.), Quaternion(Vector(0., 0., 1.), kPi / 2.));
  const Frame f2(Point(1., 0., 0., f1), Quaternion(Vector(0., 0., 1., f1), kPi / 2.));
  // By hand: f1's x axis is global y, so f2's origin is (0, 1, 5); f2 is a half turn about z,
  // so its x axis is global -x.
  ExpectNear(f2.GetOriginEigen(), Eigen::Vector3d(0., 1., 5.), 1e-15);
  ExpectNear(f2.GetXAxis().GetEigen(), Eigen::Vector3d(-1., 0., 0.), 1e-15);
  ExpectNear(f2.GetYAxis().GetEigen(), Eigen::Vector3d(0., -1., 0.), 1e-15);
  // The orientation is normalised even when given unnormalised.
  const Frame f3(Point(), Quaternion(2., 0., 0., 0.));
  EXPECT_EQ(f3.GetOrientationEigen().w(), 1.);
}

TEST(Frame, MovingAFrameMovesWhatIsExpressedInIt) {
  Frame body(Point(0., 0., 0.), Quaternion());
  const Point tip(1., 0., 0., body);
  body.SetOrigin(Point(0., 2., 0.));
  body.SetOrientation(Quaternion(Vector(0., 0., 1.), kPi / 2.));
  // By hand: tip = origin (0, 2, 0) + global image of x under a quarter turn about z (= y).
  ExpectNear(Point(tip, Frame::Global()).GetEigen(), Eigen::Vector3d(0., 3., 0.), 1e-15);
  // Set() with arguments expressed in the frame itself uses its placement before the call.
  body.Set(Point(1., 0., 0., body), Quaternion(Vector(0., 0., 1., body), kPi / 2.));
  ExpectNear(body.GetOriginEigen(), Eigen::Vector3d(0., 3., 0.), 1e-15);
  ExpectNear(body.GetXAxis().GetEigen(), Eigen::Vector3d(-1., 0., 0.), 1e-15);
}

TEST(Frame, QuaternionReexpression) {
  // An orientation q given in f, expressed in global: R_f • q (thesis §C.5.2,
  // Quaternion(q, frame)).
  const Frame f(Point(3., 0., 0.), Quaternion(Vector(0., 0., 1.), kPi / 2.));
  const Quaternion q(Vector(1., 0., 0., f), kPi / 2.); // quarter turn about f's x = global y
  const Quaternion qg(q, Frame::Global());
  // Reference: rotating by qg equals rotating about z then about the rotated x, i.e. the global
  // matrix Rz(π/2) * Rx(π/2) (Rodrigues), applied to a few vectors.
  const Eigen::Matrix3d expected =
      GeomTest::Rodrigues(Eigen::Vector3d::UnitZ(), kPi / 2.) * GeomTest::Rodrigues(Eigen::Vector3d::UnitX(), kPi / 2.);
  for (int i = 0; i < 3; ++i) {
    const Vector e(Eigen::Vector3d::Unit(i));
    ExpectNear(qg.Rotate(e).GetEigen(), expected.col(i), 1e-15);
  }
  // Round trip back into f.
  const Quaternion back(qg, f);
  EXPECT_EQ(&back.GetFrame(), &f);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(back[i], q[i], 1e-15);
}
