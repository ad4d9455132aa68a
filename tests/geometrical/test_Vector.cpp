// Vector and Point algebra (thesis §2.4.1).
#include "GranOO/Geometrical/Point.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

using Geom::Frame;
using Geom::Point;
using Geom::Vector;

TEST(Vector, ConstructorsOfTheThesis) {
  // Thesis §2.4.1: the overloaded constructors.
  const Vector v1(0., 0., 0.);
  const Vector v2;
  const Point p1(1., 2., 3.);
  const Point p2(4., 6., 8.);
  const Vector v3(p1, p2);
  EXPECT_TRUE(v1.IsNull());
  EXPECT_TRUE(v2.IsNull());
  EXPECT_TRUE(v2.GetFrame().IsGlobal());
  // b - a by hand: (4-1, 6-2, 8-3).
  EXPECT_EQ(v3, Vector(3., 4., 5.));
  const Vector fromEigen(Eigen::Vector3d(1., 2., 3.));
  EXPECT_EQ(fromEigen, Vector(1., 2., 3.));
  const Frame f;
  const Vector inF(1., 2., 3., f);
  EXPECT_EQ(&inF.GetFrame(), &f);
  EXPECT_FALSE(f.IsGlobal());
}

TEST(Vector, AccessorsAndIndex) {
  Vector v(1., 2., 3.);
  EXPECT_EQ(v.X(), 1.);
  EXPECT_EQ(v.Y(), 2.);
  EXPECT_EQ(v.Z(), 3.);
  EXPECT_EQ(v[0], 1.);
  EXPECT_EQ(v[1], 2.);
  EXPECT_EQ(v[2], 3.);
  v[1] = 7.;
  v.Z() = 9.;
  v.GetEigen().x() = -1.;
  EXPECT_EQ(v, Vector(-1., 7., 9.));
}

TEST(Vector, Arithmetic) {
  // Expected values by hand, exact in binary floating point.
  const Vector a(1., 2., 3.);
  const Vector b(-4., 0.5, 2.);
  EXPECT_EQ(a + b, Vector(-3., 2.5, 5.));
  EXPECT_EQ(a - b, Vector(5., 1.5, 1.));
  EXPECT_EQ(-a, Vector(-1., -2., -3.));
  EXPECT_EQ(a * 2., Vector(2., 4., 6.));
  EXPECT_EQ(2. * a, Vector(2., 4., 6.));
  EXPECT_EQ(a / 2., Vector(0.5, 1., 1.5));
  Vector c = a;
  c += b;
  EXPECT_EQ(c, a + b);
  c -= b;
  EXPECT_EQ(c, a);
  c *= 4.;
  EXPECT_EQ(c, Vector(4., 8., 12.));
  c /= 8.;
  EXPECT_EQ(c, Vector(0.5, 1., 1.5));
  // Dot: 1*(-4) + 2*0.5 + 3*2 = 3.
  EXPECT_EQ(a * b, 3.);
  EXPECT_EQ(a.Dot(b), 3.);
  // Cross by the determinant rule: (2*2 - 3*0.5, 3*(-4) - 1*2, 1*0.5 - 2*(-4)).
  EXPECT_EQ(a ^ b, Vector(2.5, -14., 8.5));
  EXPECT_EQ(a.Cross(b), Vector(2.5, -14., 8.5));
  // Right-handed basis: x ∧ y = z.
  EXPECT_EQ(Vector(1., 0., 0.) ^ Vector(0., 1., 0.), Vector(0., 0., 1.));
}

TEST(Vector, NormsAndNormalisation) {
  const Vector v(3., 4., 12.); // 3-4-12-13 Pythagorean quadruple
  EXPECT_EQ(v.GetSquaredNorm(), 169.);
  EXPECT_EQ(v.GetNorm(), 13.);
  const Vector u = v.Unit();
  EXPECT_NEAR(u.X(), 3. / 13., 1e-16);
  EXPECT_NEAR(u.Y(), 4. / 13., 1e-16);
  EXPECT_NEAR(u.Z(), 12. / 13., 1e-16);
  EXPECT_EQ(v, Vector(3., 4., 12.)); // Unit() leaves v alone
  Vector w = v;
  w.Normalize();
  EXPECT_EQ(w, u);
  EXPECT_NEAR(w.GetNorm(), 1., 1e-15);
}

TEST(Vector, IsNull) {
  EXPECT_TRUE(Vector().IsNull());
  EXPECT_FALSE(Vector(1e-300, 0., 0.).IsNull());
  EXPECT_TRUE(Vector(1e-10, 0., 0.).IsNull(1e-9));
  EXPECT_FALSE(Vector(1e-8, 0., 0.).IsNull(1e-9));
  // Boundary: norm exactly equal to the tolerance counts as null.
  EXPECT_TRUE(Vector(3., 4., 0.).IsNull(5.));
}

TEST(Vector, OrthogonalVectorIsUnitAndOrthogonal) {
  GeomTest::Random rnd(42);
  const double scales[] = {1., 1e-300, 1e300, 1e-3};
  for (double scale : scales) {
    for (int n = 0; n < 200; ++n) {
      const Vector v(rnd.Vector() * scale);
      const Vector o = v.GetOrthogonalVector();
      // Reference: unit norm and zero dot product with the unit input, to rounding.
      EXPECT_NEAR(o.GetNorm(), 1., 1e-15);
      EXPECT_NEAR(o.GetEigen().dot(v.GetEigen() / v.GetEigen().cwiseAbs().maxCoeff()), 0., 1e-15);
    }
  }
  // Axis-aligned inputs, including each axis, and the null vector (any unit vector will do).
  const Vector axes[] = {Vector(1., 0., 0.), Vector(0., 1., 0.), Vector(0., 0., 1.),
                         Vector(0., 0., -5.), Vector()};
  for (const Vector& v : axes) {
    const Vector o = v.GetOrthogonalVector();
    EXPECT_EQ(o.GetNorm(), 1.);
    EXPECT_EQ(o * v, 0.);
  }
}

TEST(Vector, StreamOutput) {
  std::ostringstream out;
  out << Vector(1., 2.5, -3.);
  EXPECT_EQ(out.str(), "(1, 2.5, -3)");
}

TEST(Point, ArithmeticAndDistance) {
  const Point p(1., 2., 3.);
  const Vector v(0.5, -1., 2.);
  EXPECT_EQ(p + v, Point(1.5, 1., 5.));
  EXPECT_EQ(p - v, Point(0.5, 3., 1.));
  EXPECT_EQ(Point(4., 6., 15.) - p, Vector(3., 4., 12.));
  // 3-4-12-13 again.
  EXPECT_EQ(Geom::Distance(Point(4., 6., 15.), p), 13.);
  Point q = p;
  q += v;
  EXPECT_EQ(q, p + v);
  q -= v;
  EXPECT_EQ(q, p);
  EXPECT_EQ(p.GetPositionVector(), Vector(1., 2., 3.));
  EXPECT_EQ(p[0], 1.);
  EXPECT_EQ(p[2], 3.);
  EXPECT_EQ(Point(), Point(0., 0., 0.));
  EXPECT_EQ(Point(Eigen::Vector3d(1., 2., 3.)), p);
}
