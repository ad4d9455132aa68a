#pragma once

#include "GranOO/Geometrical/Frame.hpp"
#include "GranOO/Util/Contract.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <iosfwd>
#include <string>
#include <type_traits>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace Geom {

class Point;

namespace Detail {

// Tag of the constructors that leave a Vector or Point uninitialised, for the operators below
// that write the whole object with one store. Internal.
struct UninitializedTag {};

// Vector and Point are laid out as one 32-byte, 32-byte-aligned record {x, y, z, frame}: the
// Eigen::Vector3d components then the frame pointer (checked by static_asserts in the classes).
// Under AVX their constructors, copies and component-wise operators move whole records: one
// 256-bit load per operand, the arithmetic on lanes 0..2 (a single masked instruction for +, -
// and * with AVX-512), the frame pointer's bits carried over untouched in lane 3 and one 256-bit
// store. Left to itself, the compiler writes the three doubles and the pointer with three or four
// stores per element. The pointer's bits are never used as a double: no arithmetic touches them,
// so they can raise no floating-point flag and cost no subnormal slowdown.
// The frame of a result is its first operand's (the operators check, under contracts, that both
// operands share it). Sums, differences, products and quotients by a scalar and negations are
// bit-identical to the scalar code (the same IEEE operation on each component); the cross
// product and the rotation (AVX-512 only) may differ from it in the last bit, by where fused
// multiply-adds round, as the compiler's own contraction of the scalar code may.
#if defined(__AVX__)
inline __m256d LoadRecord(const void* p) { return _mm256_loadu_pd(static_cast<const double*>(p)); }
inline void StoreRecord(void* p, __m256d r) { _mm256_storeu_pd(static_cast<double*>(p), r); }
// The record {x, y, z, frame} in a register (the pointer's bits in lane 3).
inline __m256d MakeRecord(double x, double y, double z, const void* frame) {
  double bits;
  std::memcpy(&bits, &frame, sizeof bits);
  return _mm256_set_pd(bits, z, y, x);
}

#if defined(__AVX512F__) && defined(__AVX512VL__)
// Merge-masking: lanes 0..2 computed, lane 3 copied from `a` (masked-off lanes raise no flag).
inline __m256d RecordMul(__m256d a, __m256d s) { return _mm256_mask_mul_pd(a, 0x7, a, s); }
inline __m256d RecordAdd(__m256d a, __m256d b) { return _mm256_mask_add_pd(a, 0x7, a, b); }
inline __m256d RecordSub(__m256d a, __m256d b) { return _mm256_mask_sub_pd(a, 0x7, a, b); }
// Records with AVX-512 masks: also the cross product here and the quaternion rotation.
#define GRANOO_GEOM_RECORD_AVX512 1
// a ∧ b with the frame of a: c' = a (b_y, b_z, b_x) - (a_y, a_z, a_x) b = (c_z, c_x, c_y), then
// the same rotation of the lanes gives (c_x, c_y, c_z). The pointer lane stays in place
// (permutations keep lane 3; masked off in the arithmetic).
inline __m256d RecordCross(__m256d a, __m256d b) {
  constexpr int kYZX = 1 | (2 << 2) | (0 << 4) | (3 << 6); // lanes (1, 2, 0, 3)
  const __m256d t = _mm256_mask_mul_pd(a, 0x7, _mm256_permute4x64_pd(a, kYZX), b);
  const __m256d c = _mm256_mask3_fmsub_pd(a, _mm256_permute4x64_pd(b, kYZX), t, 0x7);
  return _mm256_permute4x64_pd(c, kYZX);
}
// Rotation of the record v by the unit quaternion of coefficients q = (x, y, z, w), as
// Detail::RotateRaw: t = 2 u ∧ v, v' = v + w t + u ∧ t with u = (x, y, z); the result carries
// `frame` in lane 3.
inline __m256d RecordRotate(__m256d q, __m256d v, const void* frame) {
  constexpr int kYZX = 1 | (2 << 2) | (0 << 4) | (3 << 6); // lanes (1, 2, 0, 3)
  const __m256d w = _mm256_permute4x64_pd(q, 0xFF);
  const __m256d qp = _mm256_permute4x64_pd(q, kYZX);
  // u ∧ v, as RecordCross(q, v): lane 3 holds w (never v's pointer bits).
  const __m256d s = _mm256_mask_mul_pd(q, 0x7, qp, v);
  const __m256d uv = _mm256_mask3_fmsub_pd(q, _mm256_permute4x64_pd(v, kYZX), s, 0x7);
  const __m256d t = _mm256_permute4x64_pd(_mm256_add_pd(uv, uv), kYZX);
  // u ∧ t (every lane a real number here).
  const __m256d ut = _mm256_permute4x64_pd(
      _mm256_fmsub_pd(q, _mm256_permute4x64_pd(t, kYZX), _mm256_mul_pd(qp, t)), kYZX);
  const __m256d r = _mm256_mask3_fmadd_pd(w, t, v, 0x7); // v + w t, lane 3 from v
  double bits;
  std::memcpy(&bits, &frame, sizeof bits);
  return _mm256_mask_add_pd(_mm256_set1_pd(bits), 0x7, r, ut);
}
#else
// Plain AVX: lane 3 of each operand is replaced by a copy of its lane 2 (z) before the
// operation, so that lane 3 computes exactly what lane 2 does (no extra flag), then the frame
// pointer of `a` is blended back in.
inline __m256d RecordZInLane3(__m256d a) { return _mm256_blend_pd(a, _mm256_movedup_pd(a), 0x8); }
inline __m256d RecordKeepFrame(__m256d r, __m256d a) { return _mm256_blend_pd(r, a, 0x8); }
inline __m256d RecordMul(__m256d a, __m256d s) {
  return RecordKeepFrame(_mm256_mul_pd(RecordZInLane3(a), s), a);
}
inline __m256d RecordAdd(__m256d a, __m256d b) {
  return RecordKeepFrame(_mm256_add_pd(RecordZInLane3(a), RecordZInLane3(b)), a);
}
inline __m256d RecordSub(__m256d a, __m256d b) {
  return RecordKeepFrame(_mm256_sub_pd(RecordZInLane3(a), RecordZInLane3(b)), a);
}
#endif
// Division of lanes 0..2 by s: one 2-lane and one scalar division, the pointer lane kept by
// divsd. (A 4-lane division runs at half the rate of this pair on the AMD Zen cores measured.)
inline __m256d RecordDiv(__m256d a, double s) {
  const __m128d xy = _mm_div_pd(_mm256_castpd256_pd128(a), _mm_set1_pd(s));
  const __m128d zf = _mm_div_sd(_mm256_extractf128_pd(a, 1), _mm_set_sd(s));
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(xy), zf, 1);
}
// Sign flip of lanes 0..2 (a bit operation, exactly like the scalar negation).
inline __m256d RecordNeg(__m256d a) { return _mm256_xor_pd(a, _mm256_set_pd(0., -0., -0., -0.)); }
#endif

} // namespace Detail

class Vector;
inline Vector operator/(const Vector& v, double s);

// A free 3D vector: Cartesian components (Eigen::Vector3d) expressed in a Frame (thesis §2.4.1).
// Binary operations require both operands to be expressed in the same frame (contract
// "mixing coordinates of different frames"); convert first with Vector(v, frame). Changing the
// frame of a vector applies the rotations only. The Frame must outlive the vector.
//
// Beware of C++ precedence: `^` (cross product) binds more loosely than `+`, `-`, `*`, so write
// `(a ^ b) + c`, or use Cross().
//
// Layout: {x, y, z, frame pointer}, 32 bytes aligned on 32 (see Detail::LoadRecord above).
class alignas(32) Vector {
public:
  // Null vector in the global frame.
  Vector() { Assign(0., 0., 0., &Frame::Global()); }
  Vector(double x, double y, double z) { Assign(x, y, z, &Frame::Global()); }
  Vector(double x, double y, double z, const Frame& frame) { Assign(x, y, z, &frame); }
  // The vector from a to b, b - a. Precondition: a and b are expressed in the same frame.
  Vector(const Point& a, const Point& b);
  // Change of frame: the same geometric vector, with components expressed in `target`.
  Vector(const Vector& v, const Frame& target)
      : Vector(Frame::ConvertVector(v.v_, *v.frame_, target), target) {}
  // From Eigen components expressed in `frame` (any 3-vector expression converts). Deliberately
  // not a template on Eigen::MatrixBase: copying a plain Vector3d keeps loops over arrays of
  // vectors vectorisable by the compiler, which the generic Eigen construction path defeats.
  explicit Vector(const Eigen::Vector3d& v, const Frame& frame = Frame::Global()) {
    Assign(v.x(), v.y(), v.z(), &frame);
  }
  // Internal: uninitialised components and frame, for the operators that store a whole record.
  explicit Vector(Detail::UninitializedTag) {}
#if defined(__AVX__)
  // Copies move the whole record with one 256-bit load and store (the implicit copy would go
  // member by member, three or four stores). Vector is not trivially copyable either way:
  // Eigen::Vector3d is not. Every constructor also writes the record with one store, so that a
  // copy of a fresh result loads what one store wrote (store-to-load forwarding).
  Vector(const Vector& o) noexcept { Detail::StoreRecord(this, Detail::LoadRecord(&o)); }
  Vector& operator=(const Vector& o) noexcept {
    Detail::StoreRecord(this, Detail::LoadRecord(&o));
    return *this;
  }
#endif

  double X() const { return v_.x(); }
  double Y() const { return v_.y(); }
  double Z() const { return v_.z(); }
  double& X() { return v_.x(); }
  double& Y() { return v_.y(); }
  double& Z() { return v_.z(); }
  // Component i in {0, 1, 2} (checked: a 3D vector has no 4th component, thesis §2.4.1).
  double operator[](int i) const {
    RequireIndex(i);
    return v_[i];
  }
  double& operator[](int i) {
    RequireIndex(i);
    return v_[i];
  }
  const Eigen::Vector3d& GetEigen() const { return v_; }
  Eigen::Vector3d& GetEigen() { return v_; }
  const Frame& GetFrame() const { return *frame_; }

  Vector& operator+=(const Vector& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
#if defined(__AVX__)
    Detail::StoreRecord(this, Detail::RecordAdd(Detail::LoadRecord(this), Detail::LoadRecord(&o)));
#else
    v_ += o.v_;
#endif
    return *this;
  }
  Vector& operator-=(const Vector& o) {
    Detail::RequireSameFrame(frame_, o.frame_);
#if defined(__AVX__)
    Detail::StoreRecord(this, Detail::RecordSub(Detail::LoadRecord(this), Detail::LoadRecord(&o)));
#else
    v_ -= o.v_;
#endif
    return *this;
  }
  Vector& operator*=(double s) {
#if defined(__AVX__)
    Detail::StoreRecord(this, Detail::RecordMul(Detail::LoadRecord(this), _mm256_set1_pd(s)));
#else
    v_ *= s;
#endif
    return *this;
  }
  Vector& operator/=(double s) {
#if defined(__AVX__)
    Detail::StoreRecord(this, Detail::RecordDiv(Detail::LoadRecord(this), s));
#else
    v_ /= s;
#endif
    return *this;
  }
  Vector operator-() const {
#if defined(__AVX__)
    Vector r{Detail::UninitializedTag{}};
    Detail::StoreRecord(&r, Detail::RecordNeg(Detail::LoadRecord(this)));
    return r;
#else
    return Vector(-v_, *frame_);
#endif
  }

  double Dot(const Vector& o) const {
    Detail::RequireSameFrame(frame_, o.frame_);
    return v_.dot(o.v_);
  }
  Vector Cross(const Vector& o) const {
    Detail::RequireSameFrame(frame_, o.frame_);
#if defined(GRANOO_GEOM_RECORD_AVX512)
    Vector r{Detail::UninitializedTag{}};
    Detail::StoreRecord(&r, Detail::RecordCross(Detail::LoadRecord(this), Detail::LoadRecord(&o)));
    return r;
#else
    return Vector(v_.cross(o.v_), *frame_);
#endif
  }

  double GetNorm() const { return v_.norm(); }
  double GetSquaredNorm() const { return v_.squaredNorm(); }
  // This vector divided by its norm (precondition: not null).
  Vector Unit() const {
    RequireNotNull();
    return *this / v_.norm();
  }
  // Divide this vector by its norm, in place (precondition: not null).
  Vector& Normalize() {
    RequireNotNull();
    return *this /= v_.norm();
  }
  // True when the norm is at most tol; with tol = 0, when every component is exactly zero.
  bool IsNull(double tol = 0.) const {
    if (tol == 0.) return v_.x() == 0. && v_.y() == 0. && v_.z() == 0.;
    return v_.norm() <= tol;
  }
  // A unit vector orthogonal to this one, in the same frame. Robust for any input: built from
  // the cross product with the coordinate axis of the smallest component, after scaling, so it
  // never underflows. For the null vector (orthogonal to everything) it returns (1, 0, 0).
  Vector GetOrthogonalVector() const;

  friend bool operator==(const Vector& a, const Vector& b) {
    return a.frame_ == b.frame_ && a.v_ == b.v_;
  }
  friend bool operator!=(const Vector& a, const Vector& b) { return !(a == b); }

private:
  static void RequireIndex([[maybe_unused]] int i) {
    GRANOO_REQUIRE(i >= 0 && i <= 2,
                   "index " + std::to_string(i) + " out of range [0,2] for a 3D vector");
  }
  void RequireNotNull() const {
    GRANOO_REQUIRE(!IsNull(), "cannot normalise the null vector (its direction is undefined)");
  }

  // Writes the components and the frame (one 256-bit store under AVX).
  void Assign(double x, double y, double z, const Frame* frame) {
#if defined(__AVX__)
    Detail::StoreRecord(this, Detail::MakeRecord(x, y, z, frame));
#else
    v_ = Eigen::Vector3d(x, y, z);
    frame_ = frame;
#endif
  }

  // The record layout the SIMD operators rely on (a member so that it sees the private data).
  static constexpr bool CheckLayout() {
    static_assert(std::is_standard_layout_v<Vector>, "Vector must stay standard-layout");
    static_assert(sizeof(Vector) == 32 && alignof(Vector) == 32, "Vector is a 32-byte record");
    static_assert(offsetof(Vector, v_) == 0 && offsetof(Vector, frame_) == 24,
                  "Vector is laid out {x, y, z, frame}");
    return true;
  }

  Eigen::Vector3d v_;
  const Frame* frame_;
};

inline Vector operator+(const Vector& a, const Vector& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
#if defined(__AVX__)
  Vector r{Detail::UninitializedTag{}};
  Detail::StoreRecord(&r, Detail::RecordAdd(Detail::LoadRecord(&a), Detail::LoadRecord(&b)));
  return r;
#else
  return Vector(a.GetEigen() + b.GetEigen(), a.GetFrame());
#endif
}
inline Vector operator-(const Vector& a, const Vector& b) {
  Detail::RequireSameFrame(&a.GetFrame(), &b.GetFrame());
#if defined(__AVX__)
  Vector r{Detail::UninitializedTag{}};
  Detail::StoreRecord(&r, Detail::RecordSub(Detail::LoadRecord(&a), Detail::LoadRecord(&b)));
  return r;
#else
  return Vector(a.GetEigen() - b.GetEigen(), a.GetFrame());
#endif
}
inline Vector operator*(const Vector& v, double s) {
#if defined(__AVX__)
  Vector r{Detail::UninitializedTag{}};
  Detail::StoreRecord(&r, Detail::RecordMul(Detail::LoadRecord(&v), _mm256_set1_pd(s)));
  return r;
#else
  return Vector(v.GetEigen() * s, v.GetFrame());
#endif
}
// s * v equals v * s component by component (IEEE multiplication commutes).
inline Vector operator*(double s, const Vector& v) { return v * s; }
inline Vector operator/(const Vector& v, double s) {
#if defined(__AVX__)
  Vector r{Detail::UninitializedTag{}};
  Detail::StoreRecord(&r, Detail::RecordDiv(Detail::LoadRecord(&v), s));
  return r;
#else
  return Vector(v.GetEigen() / s, v.GetFrame());
#endif
}
// Dot product (thesis style, `v * w`).
inline double operator*(const Vector& a, const Vector& b) { return a.Dot(b); }
// Cross product (the thesis's ∧). Mind the precedence: parenthesise `(a ^ b)`.
inline Vector operator^(const Vector& a, const Vector& b) { return a.Cross(b); }

// Writes "(x, y, z)".
std::ostream& operator<<(std::ostream& out, const Vector& v);

} // namespace Geom

// Vector(const Point&, const Point&) is defined inline in Point.hpp.
#include "GranOO/Geometrical/Point.hpp"
