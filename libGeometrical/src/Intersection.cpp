#include "GranOO/Geometrical/Intersection.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace Geom {

namespace {

// Centre of a sphere expressed in the local frame of another shape.
Eigen::Vector3d CentreIn(const Sphere& s, const Frame& frame) {
  return Frame::ConvertPoint(s.GetFrame().GetOriginEigen(), Frame::Global(), frame);
}

} // namespace

bool Intersection::SphereSphere(const Sphere& a, const Sphere& b) {
  const double r = a.GetRadius() + b.GetRadius();
  return (a.GetFrame().GetOriginEigen() - b.GetFrame().GetOriginEigen()).squaredNorm() <= r * r;
}

bool Intersection::SphereBox(const Sphere& s, const Box& b) {
  const Eigen::Vector3d c = CentreIn(s, b.GetFrame());
  const Eigen::Vector3d h = b.GetHalfSize();
  // Closest point of the solid box: clamp each local coordinate.
  const Eigen::Vector3d closest = c.cwiseMax(-h).cwiseMin(h);
  return (c - closest).squaredNorm() <= s.GetRadius() * s.GetRadius();
}

bool Intersection::SpherePlane(const Sphere& s, const Plane& p) {
  return std::abs(p.SignedDistance(s.GetCenter())) <= s.GetRadius();
}

bool Intersection::SphereCylinder(const Sphere& s, const Cylinder& cyl) {
  const Eigen::Vector3d c = CentreIn(s, cyl.GetFrame());
  const double R = cyl.GetRadius();
  // Closest point of the solid cylinder: clamp the axial coordinate, then bring the radial part
  // back onto the lateral surface when it lies outside.
  Eigen::Vector3d closest(std::clamp(c.x(), -0.5 * cyl.GetLength(), 0.5 * cyl.GetLength()), c.y(),
                          c.z());
  const double rho2 = c.y() * c.y() + c.z() * c.z();
  if (rho2 > R * R) {
    const double rho = std::sqrt(rho2);
    closest.y() = c.y() * R / rho;
    closest.z() = c.z() * R / rho;
  }
  return (c - closest).squaredNorm() <= s.GetRadius() * s.GetRadius();
}

bool Intersection::BoxBox(const Box& boxA, const Box& boxB) {
  // Work in A's frame. R(i, j) = A_i · B_j: column j is B's axis j in A's coordinates.
  const Eigen::Quaterniond& qa = boxA.GetFrame().GetOrientationEigen();
  const Eigen::Quaterniond& qb = boxB.GetFrame().GetOrientationEigen();
  const Eigen::Matrix3d R = (qa.conjugate() * qb).toRotationMatrix();
  const Eigen::Vector3d t = boxA.GetFrame().VectorFromGlobal(boxB.GetFrame().GetOriginEigen() -
                                                             boxA.GetFrame().GetOriginEigen());
  const Eigen::Vector3d a = boxA.GetHalfSize();
  const Eigen::Vector3d b = boxB.GetHalfSize();
  const Eigen::Matrix3d absR = R.cwiseAbs();

  // Rounding margin: every quantity below is a sum of products of t, a, b with entries of R
  // (each of norm <= 1), so its rounding error is a few ulps of this scale. An axis separates
  // only when the gap exceeds the margin; degenerate cross axes (parallel edges), whose
  // projections are pure rounding noise, therefore never separate.
  const double scale = t.cwiseAbs().sum() + a.sum() + b.sum();
  const double margin = 16. * std::numeric_limits<double>::epsilon() * scale;

  // Face normals of A: L = A_i.
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > a[i] + absR.row(i).dot(b) + margin) return false;
  }
  // Face normals of B: L = B_j.
  for (int j = 0; j < 3; ++j) {
    if (std::abs(t.dot(R.col(j))) > absR.col(j).dot(a) + b[j] + margin) return false;
  }
  // Edge cross products: L = A_i ∧ B_j (not normalised; all terms share the factor ||L||).
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = a[i1] * absR(i2, j) + a[i2] * absR(i1, j);
      const double rb = b[j1] * absR(i, j2) + b[j2] * absR(i, j1);
      const double tl = std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j));
      if (tl > ra + rb + margin) return false;
    }
  }
  return true;
}

bool Intersection::Intersects(const Shape& a, const Shape& b) {
  const auto* sa = dynamic_cast<const Sphere*>(&a);
  const auto* sb = dynamic_cast<const Sphere*>(&b);
  const auto* ba = dynamic_cast<const Box*>(&a);
  const auto* bb = dynamic_cast<const Box*>(&b);
  if (sa && sb) return SphereSphere(*sa, *sb);
  if (ba && bb) return BoxBox(*ba, *bb);
  if (sa || sb) {
    const Sphere& s = sa ? *sa : *sb;
    const Shape& other = sa ? b : a;
    if (const auto* box = dynamic_cast<const Box*>(&other)) return SphereBox(s, *box);
    if (const auto* plane = dynamic_cast<const Plane*>(&other)) return SpherePlane(s, *plane);
    if (const auto* cyl = dynamic_cast<const Cylinder*>(&other)) return SphereCylinder(s, *cyl);
  }
  throw Util::Error(std::string("no intersection test between a ") + a.GetTypeName() + " and a " +
                        b.GetTypeName(),
                    {},
                    "available: Sphere-Sphere, Sphere-Box, Sphere-Plane, Sphere-Cylinder, Box-Box");
}

} // namespace Geom
