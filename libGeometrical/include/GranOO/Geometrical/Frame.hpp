#pragma once

#include "GranOO/Util/Contract.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#if defined(__AVX__) && defined(__FMA__)
#include <immintrin.h>
#endif

// libGeometrical (thesis §2.4.1): frame-aware points, vectors, quaternions and
// matrices, and the shapes built on them. Every coordinate object stores its components and a
// pointer to the Frame they are expressed in. Binary operations require both operands to share
// the frame (a contract); changes of frame are explicit constructors, e.g. Vector(v, frame).

namespace Geom {

class Vector;
class Point;
class Quaternion;

namespace Detail {

// Contract message shared by every binary operation between two coordinates.
inline constexpr const char* kMixingFramesMessage =
    "mixing coordinates of different frames; convert one operand first with Vector(v, frame), "
    "Point(p, frame), Quaternion(q, frame) or Matrix(m, frame)";

// Checked only when GRANOO_CONTRACTS is defined; an empty inline function otherwise, so the
// optimised build pays nothing.
inline void RequireSameFrame([[maybe_unused]] const void* a, [[maybe_unused]] const void* b) {
  GRANOO_REQUIRE(a == b, kMixingFramesMessage);
}

// Rotation of v by the unit quaternion q: v' = q • (0, v) • q̄ (thesis eq A.20), expanded as
// t = 2 q⃗ ∧ v, v' = v + q0 t + q⃗ ∧ t (equal to A.20 when ||q|| = 1).
inline Eigen::Vector3d RotateRaw(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
  const Eigen::Vector3d u = q.vec();
  const Eigen::Vector3d t = 2.0 * u.cross(v);
  return v + q.w() * t + u.cross(t);
}

// Inverse rotation: v' = q̄ • (0, v) • q, for a unit quaternion q.
inline Eigen::Vector3d UnRotateRaw(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
  const Eigen::Vector3d u = -q.vec();
  const Eigen::Vector3d t = 2.0 * u.cross(v);
  return v + q.w() * t + u.cross(t);
}

// Hamilton product (thesis eq A.4): Q1 • Q2 = (q1 q2 - q⃗1 · q⃗2, q1 q⃗2 + q2 q⃗1 + q⃗1 ∧ q⃗2),
// written component by component.
inline Eigen::Quaterniond HamiltonScalar(const Eigen::Quaterniond& a,
                                         const Eigen::Quaterniond& b) {
  const double w = a.w() * b.w() - (a.x() * b.x() + a.y() * b.y() + a.z() * b.z());
  const double x = a.w() * b.x() + b.w() * a.x() + (a.y() * b.z() - a.z() * b.y());
  const double y = a.w() * b.y() + b.w() * a.y() + (a.z() * b.x() - a.x() * b.z());
  const double z = a.w() * b.z() + b.w() * a.z() + (a.x() * b.y() - a.y() * b.x());
  return Eigen::Quaterniond(w, x, y, z);
}

#if defined(__AVX__) && defined(__FMA__)
// The same eq A.4 regrouped by components of Q1, on the coefficient vector (x, y, z, w):
//   Q1 • Q2 = q0 (x2, y2, z2, w2) + x1 (w2, -z2, y2, -x2) + y1 (z2, w2, -x2, -y2)
//           + z1 (-y2, x2, w2, -z2),
// one multiply and three fused multiply-adds on 4-lane vectors. Compilers vectorise the scalar
// form poorly inside loops over arrays of quaternions (their elements are 64 bytes with the
// frame pointer), hence this explicit version, as Eigen does for its own product.
inline Eigen::Quaterniond HamiltonSimd(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const double* pa = a.coeffs().data();
  const __m256d vb = _mm256_loadu_pd(b.coeffs().data());
  const __m256d b2 = _mm256_permute2f128_pd(vb, vb, 0x01); // (z2, w2, x2, y2)
  const __m256d b1 = _mm256_permute_pd(b2, 0x5);            // (w2, z2, y2, x2)
  const __m256d b3 = _mm256_permute_pd(vb, 0x5);            // (y2, x2, w2, z2)
  // Sign masks, lanes listed from x to w (_mm256_set_pd takes them from w to x).
  const __m256d s1 = _mm256_set_pd(-0., 0., -0., 0.); // (+, -, +, -)
  const __m256d s2 = _mm256_set_pd(-0., -0., 0., 0.); // (+, +, -, -)
  const __m256d s3 = _mm256_set_pd(-0., 0., 0., -0.); // (-, +, +, -)
  __m256d r = _mm256_mul_pd(_mm256_broadcast_sd(pa + 3), vb);
  r = _mm256_fmadd_pd(_mm256_broadcast_sd(pa + 0), _mm256_xor_pd(b1, s1), r);
  r = _mm256_fmadd_pd(_mm256_broadcast_sd(pa + 1), _mm256_xor_pd(b2, s2), r);
  r = _mm256_fmadd_pd(_mm256_broadcast_sd(pa + 2), _mm256_xor_pd(b3, s3), r);
  Eigen::Quaterniond q;
  _mm256_storeu_pd(q.coeffs().data(), r);
  return q;
}
#endif

inline Eigen::Quaterniond HamiltonRaw(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
#if defined(__AVX__) && defined(__FMA__)
  return HamiltonSimd(a, b);
#else
  return HamiltonScalar(a, b);
#endif
}

} // namespace Detail

// A Cartesian frame: an origin and an orientation (unit quaternion), both stored relative to the
// global frame, so that any change of frame costs one rotation (and one translation for points)
// per side, with no walk up a frame hierarchy.
//
// Lifetime: Vector, Point, Quaternion and Matrix hold a pointer to the Frame their coordinates
// are expressed in. A Frame must outlive everything expressed in it. Moving a frame
// (SetOrigin, SetOrientation) moves what is expressed in it: this is how a body frame follows its
// body. Copying a Frame makes a new, distinct frame with the same placement; coordinates of the
// two frames cannot be mixed (frames are compared by identity, not by placement).
class Frame {
public:
  // A frame placed like the global frame (origin 0, identity orientation), distinct from it.
  Frame() : origin_(Eigen::Vector3d::Zero()), orientation_(Eigen::Quaterniond::Identity()) {}
  // Origin and orientation may be expressed in any frame; they are converted to global. The
  // orientation is normalised (precondition: non-zero).
  Frame(const Point& origin, const Quaternion& orientation);
  // Placement given directly in global coordinates (orientation normalised).
  Frame(const Eigen::Vector3d& globalOrigin, const Eigen::Quaterniond& globalOrientation);

  // The global frame ("Frame<_3D>::Global" of thesis §2.4.1). Immutable.
  static const Frame& Global() {
    static const Frame global;
    return global;
  }
  // True only for Frame::Global() itself.
  bool IsGlobal() const { return this == &Global(); }

  // Origin and orientation, expressed in the global frame.
  Point GetOrigin() const;
  Quaternion GetOrientation() const;
  const Eigen::Vector3d& GetOriginEigen() const { return origin_; }
  const Eigen::Quaterniond& GetOrientationEigen() const { return orientation_; }
  // Unit axes of this frame, expressed in the global frame.
  Vector GetXAxis() const;
  Vector GetYAxis() const;
  Vector GetZAxis() const;

  // Move the frame. The arguments may be expressed in any frame (including this one: its
  // placement before the call is used for the conversion).
  void SetOrigin(const Point& origin);
  void SetOrientation(const Quaternion& orientation);
  void Set(const Point& origin, const Quaternion& orientation);

  // Raw changes of frame on Eigen components (used by the coordinate classes).
  Eigen::Vector3d VectorToGlobal(const Eigen::Vector3d& local) const {
    return Detail::RotateRaw(orientation_, local);
  }
  Eigen::Vector3d VectorFromGlobal(const Eigen::Vector3d& global) const {
    return Detail::UnRotateRaw(orientation_, global);
  }
  Eigen::Vector3d PointToGlobal(const Eigen::Vector3d& local) const {
    return origin_ + Detail::RotateRaw(orientation_, local);
  }
  Eigen::Vector3d PointFromGlobal(const Eigen::Vector3d& global) const {
    return Detail::UnRotateRaw(orientation_, global - origin_);
  }
  // An orientation q relative to this frame, relative to the global frame: R • q.
  Eigen::Quaterniond OrientationToGlobal(const Eigen::Quaterniond& local) const {
    return Detail::HamiltonRaw(orientation_, local);
  }
  // An orientation q relative to the global frame, relative to this frame: R̄ • q.
  Eigen::Quaterniond OrientationFromGlobal(const Eigen::Quaterniond& global) const {
    return Detail::HamiltonRaw(orientation_.conjugate(), global);
  }

  // Components of a vector, point or orientation expressed in `from`, re-expressed in `to`
  // (vectors: rotations only; points: rotations and origin translations). Same frame: a copy;
  // the global frame on either side costs nothing.
  static Eigen::Vector3d ConvertVector(const Eigen::Vector3d& v, const Frame& from,
                                       const Frame& to) {
    if (&from == &to) return v;
    const Eigen::Vector3d global = from.IsGlobal() ? v : from.VectorToGlobal(v);
    return to.IsGlobal() ? global : to.VectorFromGlobal(global);
  }
  static Eigen::Vector3d ConvertPoint(const Eigen::Vector3d& p, const Frame& from,
                                      const Frame& to) {
    if (&from == &to) return p;
    const Eigen::Vector3d global = from.IsGlobal() ? p : from.PointToGlobal(p);
    return to.IsGlobal() ? global : to.PointFromGlobal(global);
  }
  static Eigen::Quaterniond ConvertOrientation(const Eigen::Quaterniond& q, const Frame& from,
                                               const Frame& to) {
    if (&from == &to) return q;
    const Eigen::Quaterniond global = from.IsGlobal() ? q : from.OrientationToGlobal(q);
    return to.IsGlobal() ? global : to.OrientationFromGlobal(global);
  }

private:
  Eigen::Vector3d origin_;
  Eigen::Quaterniond orientation_;
};

} // namespace Geom
