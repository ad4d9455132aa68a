#pragma once

#include <Eigen/Geometry>

#include <cmath>

namespace DEM {

// Small exact rotation helpers used in the hot loops. Each is exact (to round-off) for any
// angle; the small-angle branches are Taylor series truncated below double precision, which
// avoids trigonometric calls for the overwhelmingly common case of tiny per-step rotations.
struct RotationMath {
  // angle / sin(angle) for angle = atan2(s, c) with s = sin >= 0, c = cos.
  static double AngleOverSine(double s, double c) {
    if (s < 1e-2 && c > 0.) {
      // asin(s)/s = 1 + s^2/6 + 3 s^4/40 + 5 s^6/112 + 35 s^8/1152 + O(s^10): error < 1e-20.
      const double s2 = s * s;
      return 1. + s2 * (1. / 6. + s2 * (3. / 40. + s2 * (5. / 112. + s2 * (35. / 1152.))));
    }
    return std::atan2(s, c) / s;
  }

  // Rotation vector of the shortest arc taking unit vector a onto unit vector b.
  static Eigen::Vector3d RotationVectorFromTo(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d axis = a.cross(b); // |axis| = sin(angle)
    const double s = axis.norm();
    if (s == 0.) return Eigen::Vector3d::Zero(); // parallel (antiparallel is not a bond state)
    return axis * AngleOverSine(s, a.dot(b));
  }

  // Signed angle from unit vector a to unit vector b about unit axis n (a, b orthogonal to n).
  static double SignedAngleAbout(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& n) {
    const double s = n.dot(a.cross(b));
    const double c = a.dot(b);
    return s >= 0. ? s * AngleOverSine(s, c) : s * AngleOverSine(-s, c);
  }

  // Image of w (orthogonal to unit a) under the shortest-arc rotation taking unit a onto unit b:
  // R w = w - (b.w)/(1 + a.b) (a + b). No trigonometry; a = -b is excluded.
  static Eigen::Vector3d TransportOrthogonal(const Eigen::Vector3d& w, const Eigen::Vector3d& a,
                                             const Eigen::Vector3d& b) {
    return w - (b.dot(w) / (1. + a.dot(b))) * (a + b);
  }

  // Unit quaternion exp(v/2): the rotation of angle |v| about v/|v|.
  static Eigen::Quaterniond FromRotationVector(const Eigen::Vector3d& v) {
    const double angle = v.norm();
    const double h = 0.5 * angle;
    double c, sincHalf; // sincHalf = sin(h)/angle
    if (h < 1e-3) {
      const double h2 = h * h;
      c = 1. - h2 * (0.5 - h2 * (1. / 24. - h2 / 720.));
      sincHalf = 0.5 * (1. - h2 * (1. / 6. - h2 * (1. / 120. - h2 / 5040.)));
    } else {
      c = std::cos(h);
      sincHalf = std::sin(h) / angle;
    }
    return {c, sincHalf * v.x(), sincHalf * v.y(), sincHalf * v.z()};
  }
};

} // namespace DEM
