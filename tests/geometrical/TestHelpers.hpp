#pragma once

// Independent reference formulas for the libGeometrical tests (written from the textbook
// definitions, not from the library code).

#include <Eigen/Core>

#include <cmath>
#include <random>

namespace GeomTest {

inline constexpr double kPi = 3.14159265358979323846;

// Rodrigues' rotation formula: R = I + sinθ K + (1 - cosθ) K², K the cross-product matrix of
// the unit axis k.
inline Eigen::Matrix3d Rodrigues(const Eigen::Vector3d& axis, double angle) {
  const Eigen::Vector3d k = axis / axis.norm();
  Eigen::Matrix3d K;
  K << 0., -k.z(), k.y(), //
      k.z(), 0., -k.x(),  //
      -k.y(), k.x(), 0.;
  return Eigen::Matrix3d::Identity() + std::sin(angle) * K + (1. - std::cos(angle)) * K * K;
}

// Rodrigues applied to a vector: v cosθ + (k ∧ v) sinθ + k (k·v)(1 - cosθ).
inline Eigen::Vector3d RodriguesRotate(const Eigen::Vector3d& axis, double angle,
                                       const Eigen::Vector3d& v) {
  const Eigen::Vector3d k = axis / axis.norm();
  return v * std::cos(angle) + k.cross(v) * std::sin(angle) + k * k.dot(v) * (1. - std::cos(angle));
}

// Fixed-seed random data.
class Random {
public:
  explicit Random(unsigned seed) : engine_(seed) {}
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  Eigen::Vector3d Vector(double lo = -1., double hi = 1.) {
    return Eigen::Vector3d(Uniform(lo, hi), Uniform(lo, hi), Uniform(lo, hi));
  }
  // A non-degenerate direction (norm in [0.1, sqrt(3)]).
  Eigen::Vector3d Axis() {
    for (;;) {
      const Eigen::Vector3d v = Vector();
      if (v.norm() > 0.1) return v;
    }
  }

private:
  std::mt19937_64 engine_;
};

} // namespace GeomTest
