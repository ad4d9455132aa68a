// Contract checks (thesis §2.4.1, robustness): compiled in with GRANOO_CONTRACTS (Debug builds),
// compiled out otherwise.
#include "GranOO/Geometrical/Box.hpp"
#include "GranOO/Geometrical/Matrix.hpp"
#include "GranOO/Geometrical/Point.hpp"
#include "GranOO/Geometrical/Quaternion.hpp"
#include "GranOO/Geometrical/Sphere.hpp"
#include "GranOO/Geometrical/Vector.hpp"
#include "GranOO/Util/Contract.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace Geom;

// The frame pointer is the only addition to the Eigen storage.
static_assert(sizeof(Vector) == sizeof(Eigen::Vector3d) + sizeof(void*));
static_assert(sizeof(Point) == sizeof(Eigen::Vector3d) + sizeof(void*));

#ifdef GRANOO_CONTRACTS

namespace {

// Runs f, expects a ContractViolation whose message contains `expected`.
template <typename F>
void ExpectViolation(F&& f, const std::string& expected) {
  try {
    f();
    ADD_FAILURE() << "no contract violation; expected: " << expected;
  } catch (const Util::ContractViolation& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

const std::string kMixing = "mixing coordinates of different frames";
const std::string kHint = "convert one operand first with Vector(v, frame)";

} // namespace

TEST(Contracts, MixingFramesIsForbidden) {
  const Frame f1(Point(1., 0., 0.), Quaternion(Vector(0., 0., 1.), 0.5));
  const Vector g(1., 2., 3.);
  const Vector l(1., 2., 3., f1);
  const Point pg(1., 2., 3.);
  const Point pl(1., 2., 3., f1);
  ExpectViolation([&] { (void)(g + l); }, kMixing);
  ExpectViolation([&] { (void)(g + l); }, kHint);
  ExpectViolation([&] { (void)(g - l); }, kMixing);
  ExpectViolation([&] { (void)(g * l); }, kMixing);
  ExpectViolation([&] { (void)(g ^ l); }, kMixing);
  ExpectViolation([&] { Vector v = g; v += l; }, kMixing);
  ExpectViolation([&] { Vector v = g; v -= l; }, kMixing);
  ExpectViolation([&] { (void)(pg + l); }, kMixing);
  ExpectViolation([&] { (void)(pg - l); }, kMixing);
  ExpectViolation([&] { (void)(pg - pl); }, kMixing);
  ExpectViolation([&] { (void)Distance(pg, pl); }, kMixing);
  ExpectViolation([&] { (void)Vector(pg, pl); }, kMixing);
  const Quaternion qg;
  const Quaternion ql(1., 0., 0., 0., f1);
  ExpectViolation([&] { (void)(qg * ql); }, kMixing);
  ExpectViolation([&] { (void)(qg + ql); }, kMixing);
  ExpectViolation([&] { (void)qg.Rotate(l); }, kMixing);
  ExpectViolation([&] { (void)qg.Derivative(l); }, kMixing);
  ExpectViolation([&] { Quaternion q; q.SetVecFromTo(g, l); }, kMixing);
  ExpectViolation([&] { (void)(Matrix::Identity() * l); }, kMixing);
  ExpectViolation([&] { (void)(Matrix::Identity() * Matrix::Identity(f1)); }, kMixing);
  // After an explicit change of frame, the same operations are fine.
  EXPECT_NO_THROW((void)(g + Vector(l, Frame::Global())));
  EXPECT_NO_THROW((void)(pg - Point(pl, Frame::Global())));
  EXPECT_NO_THROW((void)(qg * Quaternion(ql, Frame::Global())));
}

TEST(Contracts, IndexOutOfRange) {
  Vector v(1., 2., 3.);
  ExpectViolation([&] { (void)v[3]; }, "index 3 out of range [0,2] for a 3D vector");
  ExpectViolation([&] { v[-1] = 0.; }, "index -1 out of range [0,2] for a 3D vector");
  const Point p;
  ExpectViolation([&] { (void)p[3]; }, "index 3 out of range [0,2] for a 3D point");
  const Quaternion q;
  ExpectViolation([&] { (void)q[4]; }, "index 4 out of range [0,3] for a quaternion");
  EXPECT_NO_THROW((void)q[3]);
  const Matrix m;
  ExpectViolation([&] { (void)m(0, 3); }, "index (0, 3) out of range [0,2] for a 3x3 matrix");
}

TEST(Contracts, OtherPreconditions) {
  ExpectViolation([] { (void)Vector().Unit(); }, "cannot normalise the null vector");
  ExpectViolation([] { Vector v; v.Normalize(); }, "cannot normalise the null vector");
  ExpectViolation([] { Quaternion q(0., 0., 0., 0.); q.Normalize(); }, "null quaternion");
  ExpectViolation([] { (void)Quaternion(0., 0., 0., 0.).Inverse(); }, "null quaternion");
  ExpectViolation([] { (void)Quaternion(2., 0., 0., 0.).Rotate(Vector(1., 0., 0.)); },
                  "a rotation needs a unit quaternion");
  ExpectViolation([] { (void)Quaternion(Vector(), 1.); }, "rotation axis must not be the null vector");
  ExpectViolation([] { Quaternion q; q.SetVecFromTo(Vector(), Vector(1., 0., 0.)); }, "non-null");
  ExpectViolation([] { (void)Quaternion::FromMatrix(Matrix::Diagonal(1., 1., -1.)); }, "rotation matrix");
  ExpectViolation([] { (void)Matrix().Inverse(); }, "singular");
  ExpectViolation([] { (void)Sphere(Point(), -1.); }, "radius must be positive");
  ExpectViolation([] { (void)Box(Frame::Global(), 1., 0., 1.); }, "edge lengths must be positive");
  ExpectViolation([] { (void)Frame(Point(), Quaternion(0., 0., 0., 0.)); }, "non-zero quaternion");
}

#else

TEST(Contracts, CompiledOutInThisBuild) {
  // Without GRANOO_CONTRACTS the checks vanish: mixing frames is not detected (and costs
  // nothing). The Debug build runs the contract tests.
  const Frame f1;
  EXPECT_NO_THROW((void)(Vector(1., 2., 3.) + Vector(1., 2., 3., f1)));
}

#endif
