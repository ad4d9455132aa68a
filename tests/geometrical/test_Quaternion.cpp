// Quaternion algebra (thesis Appendix A).
#include "GranOO/Geometrical/Matrix.hpp"
#include "GranOO/Geometrical/Quaternion.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using Geom::Frame;
using Geom::Matrix;
using Geom::Quaternion;
using Geom::Vector;
using GeomTest::kPi;

namespace {

void ExpectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

void ExpectNear(const Quaternion& actual, const Quaternion& expected, double tol) {
  EXPECT_NEAR(actual.W(), expected.W(), tol);
  EXPECT_NEAR(actual.X(), expected.X(), tol);
  EXPECT_NEAR(actual.Y(), expected.Y(), tol);
  EXPECT_NEAR(actual.Z(), expected.Z(), tol);
}

// q or -q (both represent the same rotation).
void ExpectSameRotation(const Quaternion& actual, const Quaternion& expected, double tol) {
  const double s = actual.GetEigen().coeffs().dot(expected.GetEigen().coeffs()) < 0. ? -1. : 1.;
  ExpectNear(actual * s, expected, tol);
}

Quaternion RandomRotation(GeomTest::Random& rnd) {
  return Quaternion(Vector(rnd.Axis()), rnd.Uniform(-kPi, kPi));
}

} // namespace

TEST(Quaternion, ComponentOrder) {
  // Constructor: scalar first (thesis eq A.2). operator[]: 0,1,2 vector part, 3 scalar.
  const Quaternion q(1., 2., 3., 4.);
  EXPECT_EQ(q.W(), 1.);
  EXPECT_EQ(q.X(), 2.);
  EXPECT_EQ(q.Y(), 3.);
  EXPECT_EQ(q.Z(), 4.);
  EXPECT_EQ(q[0], 2.);
  EXPECT_EQ(q[1], 3.);
  EXPECT_EQ(q[2], 4.);
  EXPECT_EQ(q[3], 1.);
  EXPECT_EQ(q.GetVectorPart(), Vector(2., 3., 4.));
  const Quaternion id;
  EXPECT_EQ(id, Quaternion(1., 0., 0., 0.));
}

TEST(Quaternion, UnitProductTableA1) {
  // Table A.1 of the thesis, row • column, with 1 = (1,0,0,0), i = (0,1,0,0), ...
  const Quaternion one(1., 0., 0., 0.), i(0., 1., 0., 0.), j(0., 0., 1., 0.), k(0., 0., 0., 1.);
  const Quaternion units[4] = {one, i, j, k};
  const Quaternion table[4][4] = {{one, i, j, k},
                                  {i, -one, k, -j},
                                  {j, -k, -one, i},
                                  {k, j, -i, -one}};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(units[r] * units[c], table[r][c]) << "row " << r << " column " << c;
    }
  }
}

TEST(Quaternion, HamiltonProductAgainstEigen) {
  // Reference: Eigen's own quaternion product.
  GeomTest::Random rnd(11);
  for (int n = 0; n < 1000; ++n) {
    const Quaternion a(rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.));
    const Quaternion b(rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.));
    const Eigen::Quaterniond e = a.GetEigen() * b.GetEigen();
    ExpectNear(a * b, Quaternion(e), 1e-14);
    Quaternion c = a;
    c *= b;
    ExpectNear(c, Quaternion(e), 1e-14);
  }
}

TEST(Quaternion, ScalarAndVectorisedProductsAgree) {
  // Both implementations of eq A.4 (the scalar one and, when compiled, the AVX one) against
  // Eigen's product, whichever is the active one.
  GeomTest::Random rnd(12);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Quaterniond a(rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.));
    const Eigen::Quaterniond b(rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.), rnd.Uniform(-2., 2.));
    const Eigen::Vector4d e = (a * b).coeffs();
    const Eigen::Vector4d s = Geom::Detail::HamiltonScalar(a, b).coeffs();
    const Eigen::Vector4d r = Geom::Detail::HamiltonRaw(a, b).coeffs();
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(s[i], e[i], 1e-14);
      EXPECT_NEAR(r[i], e[i], 1e-14);
    }
  }
}

TEST(Quaternion, ConjugateNormInverse) {
  const Quaternion q(1., 2., 3., 4.);
  EXPECT_EQ(q.Conjugate(), Quaternion(1., -2., -3., -4.)); // eq A.5
  EXPECT_EQ(q.GetSquaredNorm(), 30.);                       // 1 + 4 + 9 + 16 (eq A.6)
  EXPECT_NEAR(q.GetNorm(), std::sqrt(30.), 1e-15);         // eq A.7
  ExpectNear(q * q.Inverse(), Quaternion(), 1e-15);          // eq A.8
  ExpectNear(q.Inverse() * q, Quaternion(), 1e-15);
  // conj(Q1 • Q2) = Q̄2 • Q̄1 (eq A.11), exact with small integers.
  const Quaternion p(-1., 0.5, 2., -3.);
  EXPECT_EQ((q * p).Conjugate(), p.Conjugate() * q.Conjugate());
  Quaternion u = q;
  u.Normalize();
  EXPECT_NEAR(u.GetNorm(), 1., 1e-15);
  ExpectNear(q.Unit(), u, 0.);
  // Component-wise algebra (eq A.3).
  EXPECT_EQ(q + p, Quaternion(0., 2.5, 5., 1.));
  EXPECT_EQ(q - p, Quaternion(2., 1.5, 1., 7.));
  EXPECT_EQ(q * 2., Quaternion(2., 4., 6., 8.));
  EXPECT_EQ(2. * q, Quaternion(2., 4., 6., 8.));
  EXPECT_EQ(q / 2., Quaternion(0.5, 1., 1.5, 2.));
  EXPECT_EQ(q.Dot(p), -1. + 1. + 6. - 12.);
}

TEST(Quaternion, AxisAngleConstructor) {
  // Thesis eq A.20: Q = (cos(θ/2), p sin(θ/2)); the axis is normalised inside.
  const Quaternion q(Vector(0., 0., 2.), kPi / 2.);
  ExpectNear(q, Quaternion(std::cos(kPi / 4.), 0., 0., std::sin(kPi / 4.)), 1e-16);
  // Quarter turn about z takes x to y (right-hand rule).
  ExpectNear(q.Rotate(Vector(1., 0., 0.)).GetEigen(), Eigen::Vector3d(0., 1., 0.), 4e-16);
}

TEST(Quaternion, RotationAgreesWithRodrigues) {
  GeomTest::Random rnd(1);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d axis = rnd.Axis();
    const double angle = rnd.Uniform(-2. * kPi, 2. * kPi);
    const Eigen::Vector3d v = rnd.Vector(-3., 3.);
    const Quaternion q(Vector(axis), angle);
    // Reference: Rodrigues' formula (TestHelpers.hpp); |v| <= 3*sqrt(3).
    ExpectNear(q.Rotate(Vector(v)).GetEigen(), GeomTest::RodriguesRotate(axis, angle, v), 1e-14);
  }
}

TEST(Quaternion, RotationThenInverseIsTheIdentity) {
  GeomTest::Random rnd(2);
  for (int n = 0; n < 1000; ++n) {
    const Quaternion q = RandomRotation(rnd);
    const Vector v(rnd.Vector());
    // Reference: v itself; tolerance 1e-14 for |v| <= sqrt(3).
    ExpectNear(q.UnRotate(q.Rotate(v)).GetEigen(), v.GetEigen(), 1e-14);
    ExpectNear(q.Conjugate().Rotate(q.Rotate(v)).GetEigen(), v.GetEigen(), 1e-14);
    ExpectNear(q.Rotate(q.UnRotate(v)).GetEigen(), v.GetEigen(), 1e-14);
  }
}

TEST(Quaternion, ProductComposesRotations) {
  GeomTest::Random rnd(3);
  for (int n = 0; n < 1000; ++n) {
    const Quaternion a = RandomRotation(rnd);
    const Quaternion b = RandomRotation(rnd);
    const Vector v(rnd.Vector());
    // (a • b) v = a (b v): apply b then a.
    ExpectNear((a * b).Rotate(v).GetEigen(), a.Rotate(b.Rotate(v)).GetEigen(), 1e-14);
  }
}

TEST(Quaternion, MatrixAgreesWithRodrigues) {
  GeomTest::Random rnd(4);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d axis = rnd.Axis();
    const double angle = rnd.Uniform(-kPi, kPi);
    const Matrix m = Quaternion(Vector(axis), angle).ToMatrix();
    const Eigen::Matrix3d expected = GeomTest::Rodrigues(axis, angle);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(m(i, j), expected(i, j), 1e-14);
  }
  // The (1,1) entry of eq A.21 as printed would give 1 + ... for a half turn about y; the
  // corrected one (GAP-15) gives -1: by hand, a half turn about y maps x to -x.
  EXPECT_NEAR(Quaternion(Vector(0., 1., 0.), kPi).ToMatrix()(0, 0), -1., 1e-15);
}

TEST(Quaternion, FromMatrixInvertsToMatrix) {
  GeomTest::Random rnd(5);
  for (int n = 0; n < 2000; ++n) {
    // Angles over the whole range, including close to π where the trace is near -1.
    const double angle = n < 1000 ? rnd.Uniform(-kPi, kPi) : kPi - rnd.Uniform(0., 1e-3);
    const Quaternion q(Vector(rnd.Axis()), angle);
    ExpectSameRotation(Quaternion::FromMatrix(q.ToMatrix()), q, 1e-14);
  }
  // Exact half turns about each axis and the identity.
  ExpectSameRotation(Quaternion::FromMatrix(Matrix::Identity()), Quaternion(), 0.);
  ExpectSameRotation(Quaternion::FromMatrix(Matrix::Diagonal(1., -1., -1.)), Quaternion(0., 1., 0., 0.), 0.);
  ExpectSameRotation(Quaternion::FromMatrix(Matrix::Diagonal(-1., 1., -1.)), Quaternion(0., 0., 1., 0.), 0.);
  ExpectSameRotation(Quaternion::FromMatrix(Matrix::Diagonal(-1., -1., 1.)), Quaternion(0., 0., 0., 1.), 0.);
  // The scalar part is non-negative.
  EXPECT_GE(Quaternion::FromMatrix(Quaternion(-0.5, 0.5, 0.5, 0.5).ToMatrix()).W(), 0.);
}

TEST(Quaternion, AngleAndAxis) {
  const Quaternion q(Vector(1., 2., 2.), 1.2);
  EXPECT_NEAR(q.GetAngle(), 1.2, 1e-15);
  ExpectNear(q.GetAxis().GetEigen(), Eigen::Vector3d(1., 2., 2.) / 3., 3e-16);
  // -q is the same rotation: same angle and axis.
  EXPECT_NEAR((-q).GetAngle(), 1.2, 1e-15);
  ExpectNear((-q).GetAxis().GetEigen(), Eigen::Vector3d(1., 2., 2.) / 3., 3e-16);
  // An angle above π is reported as the shorter rotation about the opposite axis.
  const Quaternion r(Vector(0., 0., 1.), 1.5 * kPi);
  EXPECT_NEAR(r.GetAngle(), 0.5 * kPi, 1e-15);
  ExpectNear(r.GetAxis().GetEigen(), Eigen::Vector3d(0., 0., -1.), 1e-15);
  EXPECT_EQ(Quaternion().GetAngle(), 0.);
  EXPECT_EQ(Quaternion().GetAxis(), Vector(1., 0., 0.));
}

TEST(Quaternion, RotationVectorRoundTrip) {
  // Angles close to the singular ends: 0 (division by a tiny sine) and π (scalar part ~ 0).
  const double angles[] = {0., 1e-8, 1., kPi - 1e-6, kPi};
  GeomTest::Random rnd(6);
  for (double angle : angles) {
    for (int n = 0; n < 100; ++n) {
      const Eigen::Vector3d u = rnd.Axis().normalized();
      const Vector v(u * angle);
      const Quaternion q = Quaternion::FromRotationVector(v);
      EXPECT_NEAR(q.GetNorm(), 1., 1e-15);
      // Reference: the axis-angle quaternion (cos(θ/2), sin(θ/2) u) written by hand; 1e-15
      // absorbs the rounding of ||v|| (a few 1e-16 near π).
      ExpectNear(q, Quaternion(std::cos(angle / 2.), std::sin(angle / 2.) * u.x(),
                               std::sin(angle / 2.) * u.y(), std::sin(angle / 2.) * u.z()),
                 1e-15);
      // Back to the rotation vector: relative accuracy 1e-15 of the angle. A half turn (angle
      // exactly π) has two rotation vectors, ±π u: either is correct.
      Vector back = q.GetRotationVector();
      if (angle == kPi && back * v < 0.) back = -back;
      ExpectNear(back.GetEigen(), v.GetEigen(), angle * 1e-15 + 1e-300);
    }
  }
}

TEST(Quaternion, SetVecFromToMapsAOntoB) {
  GeomTest::Random rnd(8);
  auto check = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
    Quaternion q;
    q.SetVecFromTo(Vector(a), Vector(b));
    EXPECT_NEAR(q.GetNorm(), 1., 1e-15);
    // Reference: the direction of b.
    ExpectNear(q.Rotate(Vector(a / a.norm())).GetEigen(), b / b.norm(), tol);
    // Shortest arc: the angle between a and b, about an axis orthogonal to both.
    const double expectedAngle = std::atan2(a.cross(b).norm(), a.dot(b));
    EXPECT_NEAR(q.GetAngle(), expectedAngle, 1e-7); // atan2 reference ill-conditioned near π
    EXPECT_NEAR(q.GetVectorPart().GetEigen().dot(a / a.norm()), 0., 1e-15);
  };
  for (int n = 0; n < 1000; ++n) check(rnd.Axis(), rnd.Axis(), 1e-15);
  // Identical and opposite vectors (any orthogonal axis for a half turn).
  check(Eigen::Vector3d(1., 2., 3.), Eigen::Vector3d(2., 4., 6.), 1e-16);
  check(Eigen::Vector3d(1., 2., 3.), Eigen::Vector3d(-1., -2., -3.), 1e-15);
  check(Eigen::Vector3d(1., 0., 0.), Eigen::Vector3d(-1., 0., 0.), 0.);
  check(Eigen::Vector3d(0., 0., 5.), Eigen::Vector3d(0., 0., -1.), 0.);
  // Nearly opposite vectors: still mapped accurately (no cancellation in 1 + a·b).
  for (double eps : {1e-6, 1e-9, 1e-12, 1e-15}) {
    for (int n = 0; n < 100; ++n) {
      const Eigen::Vector3d a = rnd.Axis().normalized();
      const Eigen::Vector3d b = -a + eps * Vector(a).GetOrthogonalVector().GetEigen();
      check(a, b, 2e-15);
    }
  }
  // Frame: the result is expressed in the vectors' frame (as thesis §C.5.2 uses it).
  const Frame f(Geom::Point(1., 2., 3.), Quaternion(Vector(1., 0., 0.), 0.5));
  Quaternion q;
  q.SetVecFromTo(Vector(1., 0., 0., f), Vector(0., 1., 0., f));
  EXPECT_EQ(&q.GetFrame(), &f);
  ExpectNear(q, Quaternion(std::sqrt(0.5), 0., 0., std::sqrt(0.5), f), 2e-16);
}

TEST(Quaternion, DerivativeAgainstFiniteDifference) {
  // q(t) = exp(t ω/2) • q0, with exp((0, w)) = (cos|w|, sin|w| w/|w|) written by hand; then
  // q̇(0) = ½ (0, ω) • q0 (thesis eq A.24). Central difference with h = 1e-5: truncation error
  // h²/6 |q'''| <= 2e-11 |ω|³ and rounding 1e-16/h = 1e-11, so 1e-8 leaves a wide margin.
  GeomTest::Random rnd(9);
  const double h = 1e-5;
  for (int n = 0; n < 200; ++n) {
    const Quaternion q0 = RandomRotation(rnd);
    const Eigen::Vector3d omega = rnd.Vector(-5., 5.);
    auto q = [&](double t) {
      const double a = 0.5 * t * omega.norm();
      const Eigen::Vector3d u = omega.normalized();
      const Eigen::Quaterniond e(std::cos(a), std::sin(a) * u.x(), std::sin(a) * u.y(), std::sin(a) * u.z());
      return Eigen::Quaterniond(e * q0.GetEigen());
    };
    const Eigen::Vector4d fd = (q(h).coeffs() - q(-h).coeffs()) / (2. * h);
    const Quaternion d = q0.Derivative(Vector(omega));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(d[i], fd[i], 1e-8);
    // A unit quaternion's derivative is orthogonal to it.
    EXPECT_NEAR(d.Dot(q0), 0., 1e-15);
  }
}

TEST(Quaternion, StreamOutput) {
  std::ostringstream out;
  out << Quaternion(1., 2., 3., 4.);
  EXPECT_EQ(out.str(), "(1; 2, 3, 4)");
}
