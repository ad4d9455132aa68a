// Matrix (thesis §2.4.1: inertia matrix, matrix·vector product).
#include "GranOO/Geometrical/Matrix.hpp"
#include "GranOO/Geometrical/Quaternion.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

using Geom::Frame;
using Geom::Matrix;
using Geom::Quaternion;
using Geom::Vector;

TEST(Matrix, ProductsTransposeInverse) {
  const Matrix m(1., 2., 3., //
                 0., 1., 4., //
                 5., 6., 0.);
  // Row-major storage, by hand.
  EXPECT_EQ(m(0, 1), 2.);
  EXPECT_EQ(m(1, 2), 4.);
  EXPECT_EQ(m(2, 0), 5.);
  // m (1, -1, 2) = (1 - 2 + 6, 0 - 1 + 8, 5 - 6 + 0).
  EXPECT_EQ(m * Vector(1., -1., 2.), Vector(5., 7., -1.));
  EXPECT_EQ(m.Transpose()(1, 0), 2.);
  // Determinant by cofactors: 1(0 - 24) - 2(0 - 20) + 3(0 - 5) = 1.
  EXPECT_NEAR(m.Determinant(), 1., 1e-14);
  // The classic inverse of this matrix (det 1, adjugate by hand).
  const Matrix expected(-24., 18., 5., //
                        20., -15., -4., //
                        -5., 4., 1.);
  const Matrix inv = m.Inverse();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(inv(i, j), expected(i, j), 1e-13);
  const Matrix id = m * inv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(id(i, j), i == j ? 1. : 0., 1e-13);
  EXPECT_EQ(m + m, 2. * m);
  EXPECT_EQ(m - m, Matrix());
  EXPECT_EQ(m * 2., 2. * m);
  Matrix a = m;
  a += m;
  a -= m;
  a *= 3.;
  EXPECT_EQ(a, 3. * m);
}

TEST(Matrix, SphereInertia) {
  // I = (2/5) m r² Id (thesis §2.1.2; GAP-14 corrects D.8's r to r²): m = 5, r = 2 gives 8.
  const Matrix I = Matrix::SphereInertia(5., 2.);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(I(i, j), i == j ? 8. : 0.);
  EXPECT_EQ(I * Vector(1., 2., 3.), Vector(8., 16., 24.));
}

TEST(Matrix, ChangeOfFrameOfATensor) {
  // A diagonal tensor in a frame rotated by a quarter turn about z: in the global frame the x
  // and y moments swap (by hand).
  const Frame f(Geom::Point(1., 2., 3.), Quaternion(Vector(0., 0., 1.), GeomTest::kPi / 2.));
  const Matrix local = Matrix::Diagonal(1., 2., 3., f);
  const Matrix global(local, Frame::Global());
  const Matrix expected = Matrix::Diagonal(2., 1., 3.);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(global(i, j), expected(i, j), 1e-15);
  // Consistency: (M v) converted = M' (v converted), for any v.
  GeomTest::Random rnd(3);
  const Frame g(Geom::Point(), Quaternion(Vector(rnd.Axis()), 2.));
  const Matrix full(rnd.Vector().x(), 2., 3., 4., rnd.Vector().y(), 6., 7., 8., 9., f);
  const Matrix inG(full, g);
  for (int n = 0; n < 10; ++n) {
    const Vector v(rnd.Vector(), f);
    const Vector lhs(full * v, g);
    const Vector rhs = inG * Vector(v, g);
    EXPECT_NEAR(lhs.X(), rhs.X(), 1e-13);
    EXPECT_NEAR(lhs.Y(), rhs.Y(), 1e-13);
    EXPECT_NEAR(lhs.Z(), rhs.Z(), 1e-13);
  }
}
