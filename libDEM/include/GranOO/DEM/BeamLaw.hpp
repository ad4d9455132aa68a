#pragma once

#include "GranOO/DEM/BondLaw.hpp"
#include "GranOO/DEM/RotationMath.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

namespace DEM {

// Section of a circular beam of radius r: S = pi r^2, I = pi r^4 / 4, Io = 2 I (thesis §3.2).
struct BeamSection {
  double area = 0., inertia = 0., polar = 0.;
  static BeamSection Of(double radius) {
    const double area = M_PI * radius * radius;
    return {area, 0.25 * area * radius * radius, 0.5 * area * radius * radius};
  }
};

// The stiffnesses of one beam (thesis §3.2 and eq 3.13 for G).
struct BeamStiffness {
  double axial = 0.;   // E S / L0
  double bending = 0.; // 2 E I / L0
  double shear = 0.;   // 6 E I / L0^2 (transverse stiffness scale, used by the time step)
  double torsion = 0.; // G Io / L0
  double radius = 0.;  // beam radius r_mu
  double area = 0.;    // S
  double inertia = 0.; // I
  double polar = 0.;   // Io
  double failureStress = 0.;
  double bendingSection = 0.; // where the failure criterion reads the bending moment (Respond)

  static BeamStiffness From(double youngModulus, double poissonRatio, double beamRadius,
                            double restLength, double failureStress,
                            double bendingSection = 0.) {
    BeamStiffness k;
    const BeamSection s = BeamSection::Of(beamRadius);
    const double shearModulus = youngModulus / (2. * (1. + poissonRatio)); // eq 3.13
    k.radius = beamRadius;
    k.area = s.area;
    k.inertia = s.inertia;
    k.polar = s.polar;
    k.axial = youngModulus * s.area / restLength;
    k.bending = 2. * youngModulus * s.inertia / restLength;
    k.shear = 6. * youngModulus * s.inertia / (restLength * restLength);
    k.torsion = shearModulus * s.polar / restLength;
    k.failureStress = failureStress;
    k.bendingSection = bendingSection;
    return k;
  }
};

// Rest geometry of a bond: per-end body-frame axis (pointing to the other end) and reference
// direction orthogonal to it, and the rest length L0.
struct BeamRest {
  Eigen::Vector3d axis1, axis2, reference1, reference2;
  double length = 0.;
};

struct BeamResponse {
  Eigen::Vector3d force1;         // force of the beam on element 1 (element 2 gets -force1)
  Eigen::Vector3d torque1;        // torque of the beam on element 1, at its centre
  Eigen::Vector3d torque2;        // torque of the beam on element 2, at its centre
  Eigen::Vector3d theta1, theta2; // bending rotations of the ends relative to the chord
  double elongation = 0.;         // L - L0
  double twist = 0.;              // theta2x - theta1x
  double axialForce = 0.;         // N, tension positive
  double principalStress = 0.;    // sigma_I of the failure criterion (eqs 3.21-3.23)
};

// One beam at one instant, as plain numbers: a lane of the vectorised pass, or the scalar form.
struct BeamLane {
  // in
  double dx, dy, dz;             // p2 - p1
  double w1, x1, y1, z1;         // orientation of element 1
  double w2, x2, y2, z2;         // orientation of element 2
  double a1x, a1y, a1z;          // rest axis of end 1, body frame of element 1
  double m2x, m2y, m2z;          // minus the rest axis of end 2, body frame of element 2
  double r1x, r1y, r1z;          // rest reference directions, body frames
  double r2x, r2y, r2z;
  double restLength, axial, bending, torsion, radius, section;
  // out
  double f1x, f1y, f1z, t1x, t1y, t1z, t2x, t2y, t2z;
  double th1x, th1y, th1z, th2x, th2y, th2z, twist, elongation, normal, principal;
  double ux, uy, uz;     // unit chord from element 1 to element 2
  double sine2, cosine; // largest squared sine and smallest cosine of the three angles
  double eTension, eBending, eTorsion;
};

// The angle-over-sine of the kinematics, theta / sin(theta) from sin^2 and cos:
// ExactAngle for any angle, SeriesAngle (branch-free, vectorisable) while sin < 1e-2 and
// cos > 0, where its truncation error is below 1e-20.
struct ExactAngle {
  static double OverSine(double sine2, double cosine) {
    return sine2 == 0. ? 1. : RotationMath::AngleOverSine(std::sqrt(sine2), cosine);
  }
};
struct SeriesAngle {
  static constexpr double SineLimit = 1e-2;
  static double OverSine(double s2, double) {
    return 1. + s2 * (1. / 6. + s2 * (3. / 40. + s2 * (5. / 112. + s2 * (35. / 1152.))));
  }
};

// The Euler-Bernoulli beam clamped at two element centres (thesis §3.2, Appendix C), registered
// as the bond law "Beam". Its parameters are E_mu, nu_mu, the radius ratio of eq 3.5 and the
// failure threshold sigma_mu_f (0: unbreakable).
//
// Kinematics (our answer to the thesis's small-angle extraction, docs/decisions.md): each end
// stores, in its element's body frame, the bond axis and one orthogonal reference direction at
// rest. The bending rotation of end k is the exact rotation vector taking the current chord u
// onto the end's axis; the twist is the signed angle between the two ends' reference
// directions once both are carried onto the plane orthogonal to u by the shortest arc. All of
// this is invariant under any rigid motion of the pair.
//
// Respond is the one definition of the law: the vectorised pass runs it with SeriesAngle (and
// recomputes the rare bonds outside the series' range with ExactAngle), Evaluate with
// ExactAngle.
class BeamLaw final : public BondLawBase<BeamLaw> {
public:
  enum ColumnId {
    YoungModulus, PoissonRatio, Radius, FailureStress, Axial, Bending, Shear, Torsion,
    DampingRatio, BendingSection
  };
  enum Parameter {
    ParamYoungModulus, ParamRadiusRatio, ParamPoissonRatio, ParamFailureStress,
    ParamDampingRatio, ParamBendingSection
  };

  BeamLaw();

  // Always inlined: the vectorised pass needs its body in the loop.
  template <class Angle> __attribute__((always_inline)) static inline void Respond(BeamLane& l);

  static BeamResponse Evaluate(const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1,
                               const Eigen::Vector3d& p2, const Eigen::Quaterniond& q2,
                               const BeamRest& rest, const BeamStiffness& k);
  // Maximum principal stress (eqs 3.21-3.23 with the decisions of docs/decisions.md "Failure
  // criterion"): the bending moment `moment` of the section read (Respond), tau the torsional
  // shear |Mx| r / Io; only tension can break (sigma_I >= 0).
  static double PrincipalStress(double moment, double normal, double torque, double radius) {
    const BeamSection s = BeamSection::Of(radius);
    const double sigma = moment * radius / s.inertia + normal / s.area;
    const double tau = std::abs(torque) * radius / s.polar;
    return 0.5 * (sigma + std::sqrt(sigma * sigma + 4. * tau * tau));
  }
  // Strain energies by mode of the linear beam (Appendix D): tension 1/2 EA dL^2/L, torsion
  // 1/2 G Io phi^2/L, bending (2EI/L)(t1^2 + t1.t2 + t2^2).
  struct Energy {
    double tension = 0., bending = 0., torsion = 0.;
  };
  static Energy StrainEnergy(const BeamResponse& r, const BeamStiffness& k);

  BeamStiffness StiffnessOf(const BondArrays& bonds, std::uint32_t bond) const;
  static BeamRest RestOf(const BondArrays& bonds, std::uint32_t bond);

  void CheckParameters(const std::vector<double>& parameters) const override;
  void Assign(const ElementArrays& elements, BondArrays& bonds, std::uint32_t bond,
              const std::vector<double>& parameters) override;
  void Prepare(const BondPass& pass) override;
  // How many bonds the last pass computed by the exact form (rotations beyond the series).
  std::size_t OutOfSeriesCount() const {
    return static_cast<std::size_t>(std::count(outOfSeries_.begin(), outOfSeries_.end(), 1));
  }
  void Compute(const BondPass& pass, long begin, long end, BondEnergy& energy) override;
  BondResponse Evaluate(const BondArrays& bonds, std::uint32_t bond, const Eigen::Vector3d& p1,
                        const Eigen::Quaterniond& q1, const Eigen::Vector3d& p2,
                        const Eigen::Quaterniond& q2) const override;
  BondStiffness StableStiffness(const BondArrays& bonds, std::uint32_t bond) const override;
  // The four stiffnesses, from the Young modulus, Poisson ratio, radius and failure stress
  // columns and the rest length (BeamStiffness::From, as Assign).
  bool IsDerived(std::size_t column) const override {
    return column >= Axial && column <= Torsion;
  }
  double Derive(std::size_t column, const BondArrays& bonds, std::uint32_t bond) const override;

private:
  void ExactRecompute(const BondPass& pass, std::uint32_t bond, BondEnergy& energy) const;
  std::vector<std::uint8_t> outOfSeries_; // per bond, written by Compute for its block
  bool damped_ = false;                   // some bond has a damping ratio (Prepare)
  std::uint64_t dampedRevision_ = ~std::uint64_t{0}; // the columns' Revision damped_ is of
  // Damped passes: each element's predicted velocities v + dt a and w + dt dw/dt, once per
  // pass rather than once per bond end; each bond's damping coefficients c_t and c_b, again
  // only when a column, a mass or an inertia changed.
  Vec3Array predictedVelocity_, predictedAngularVelocity_;
  std::vector<double> axialDamping_, bendingDamping_;
  std::vector<double> massSeen_, inertiaSeen_;
  std::uint64_t coefficientRevision_ = ~std::uint64_t{0};
  void UpdateDampingCoefficients(const BondPass& pass);
};

// The viscous damping of one beam (thesis eq 4.8, Table 4.3; docs/decisions.md "Damping"),
// added to its reactions: on the axial mode, a force c_t (dv . u) u on element 1 with
// c_t = 2 alpha sqrt(E S / L0 * m1 m2 / (m1 + m2)); on the relative bending rotation, a torque
// c_b (dw - (dw . u) u) on element 1 and its opposite on element 2, with
// c_b = 2 alpha sqrt(E I / L0 * I1 I2 / (I1 + I2)) (E I / L0 = bending / 2 is the stiffness of
// the relative rotation, so that the mode's damping ratio is alpha). dv and dw are the
// velocities of element 2 minus those of element 1.
struct BeamDamping {
  double ct, cb; // the coefficients (Coefficients)
  double ux, uy, uz, dvx, dvy, dvz, dwx, dwy, dwz;
  double fx, fy, fz, tx, ty, tz; // out: add f to force1, t to torque1, -t to torque2

  // c_t and c_b of a beam of damping ratio alpha, stiffnesses axial (E S / L0) and bending
  // (2 E I / L0) between elements of masses m1, m2 and inertias i1, i2.
  static std::pair<double, double> Coefficients(double alpha, double axial, double bending,
                                                double m1, double m2, double i1, double i2) {
    return {2. * alpha * std::sqrt(axial * m1 * m2 / (m1 + m2)),
            2. * alpha * std::sqrt(0.5 * bending * i1 * i2 / (i1 + i2))};
  }
  void Apply() {
    const double rate = dvx * ux + dvy * uy + dvz * uz;
    fx = ct * rate * ux, fy = ct * rate * uy, fz = ct * rate * uz;
    const double spin = dwx * ux + dwy * uy + dwz * uz;
    tx = cb * (dwx - spin * ux), ty = cb * (dwy - spin * uy), tz = cb * (dwz - spin * uz);
  }
};

// v' = q v q^-1 for a unit quaternion (w, x, y, z), written out: t = 2 (q_v x v),
// v' = v + w t + q_v x t.
inline void RotateByQuaternion(double w, double x, double y, double z, double vx, double vy,
                               double vz, double& ox, double& oy, double& oz) {
  const double tx = 2. * (y * vz - z * vy);
  const double ty = 2. * (z * vx - x * vz);
  const double tz = 2. * (x * vy - y * vx);
  ox = vx + w * tx + (y * tz - z * ty);
  oy = vy + w * ty + (z * tx - x * tz);
  oz = vz + w * tz + (x * ty - y * tx);
}

template <class Angle> __attribute__((always_inline)) inline void BeamLaw::Respond(BeamLane& l) {
  const double length = std::sqrt(l.dx * l.dx + l.dy * l.dy + l.dz * l.dz);
  const double invLength = 1. / length;
  // u: X axis of the working frame (thesis §C.1.1).
  const double ux = l.dx * invLength, uy = l.dy * invLength, uz = l.dz * invLength;
  l.ux = ux, l.uy = uy, l.uz = uz;
  double a1x, a1y, a1z, a2x, a2y, a2z, e1x, e1y, e1z, e2x, e2y, e2z;
  RotateByQuaternion(l.w1, l.x1, l.y1, l.z1, l.a1x, l.a1y, l.a1z, a1x, a1y, a1z);
  RotateByQuaternion(l.w2, l.x2, l.y2, l.z2, l.m2x, l.m2y, l.m2z, a2x, a2y, a2z);
  RotateByQuaternion(l.w1, l.x1, l.y1, l.z1, l.r1x, l.r1y, l.r1z, e1x, e1y, e1z);
  RotateByQuaternion(l.w2, l.x2, l.y2, l.z2, l.r2x, l.r2y, l.r2z, e2x, e2y, e2z);
  // Bending rotations: rotation vectors of the shortest arcs u -> a1 and u -> a2.
  const double c1x = uy * a1z - uz * a1y, c1y = uz * a1x - ux * a1z, c1z = ux * a1y - uy * a1x;
  const double c2x = uy * a2z - uz * a2y, c2y = uz * a2x - ux * a2z, c2z = ux * a2y - uy * a2x;
  const double s1 = c1x * c1x + c1y * c1y + c1z * c1z, s2 = c2x * c2x + c2y * c2y + c2z * c2z;
  const double cos1 = ux * a1x + uy * a1y + uz * a1z, cos2 = ux * a2x + uy * a2y + uz * a2z;
  const double g1 = Angle::OverSine(s1, cos1), g2 = Angle::OverSine(s2, cos2);
  l.th1x = c1x * g1, l.th1y = c1y * g1, l.th1z = c1z * g1;
  l.th2x = c2x * g2, l.th2y = c2y * g2, l.th2z = c2z * g2;
  // Twist: reference directions carried onto the plane orthogonal to u by the shortest arcs
  // a_k -> u (R w = w - (u.w)/(1 + a.u) (a + u)), then their signed angle about u.
  const double h1 = (ux * e1x + uy * e1y + uz * e1z) / (1. + cos1);
  const double h2 = (ux * e2x + uy * e2y + uz * e2z) / (1. + cos2);
  const double g1x = e1x - h1 * (a1x + ux), g1y = e1y - h1 * (a1y + uy),
               g1z = e1z - h1 * (a1z + uz);
  const double g2x = e2x - h2 * (a2x + ux), g2y = e2y - h2 * (a2y + uy),
               g2z = e2z - h2 * (a2z + uz);
  const double sinTwist = ux * (g1y * g2z - g1z * g2y) + uy * (g1z * g2x - g1x * g2z) +
                          uz * (g1x * g2y - g1y * g2x);
  const double cosTwist = g1x * g2x + g1y * g2y + g1z * g2z;
  const double twist2 = sinTwist * sinTwist;
  l.twist = sinTwist * Angle::OverSine(twist2, cosTwist);
  // max/min vectorise; a chain of || does not.
  l.sine2 = std::max(std::max(s1, s2), twist2);
  l.cosine = std::min(std::min(cos1, cos2), cosTwist);
  // Reactions, eq C.31 in vector form: the Y/Z components of (theta2 + theta1) map to the
  // transverse force through u x (.), those of (theta2 + 2 theta1) to the bending torque.
  // The transverse factor 6EI/L0^2 is written 6EI/(L0 L) = 3 bending / L with the current
  // length L, so that the torques balance the force couple exactly (angular momentum is
  // conserved to round-off); the two differ by the strain, see docs/decisions.md.
  l.elongation = length - l.restLength;
  l.normal = l.axial * l.elongation;
  const double kb = l.bending, kt = l.torsion;
  const double shear = 3. * kb * invLength;
  const double sx = l.th1x + l.th2x, sy = l.th1y + l.th2y, sz = l.th1z + l.th2z;
  l.f1x = l.normal * ux + shear * (uy * sz - uz * sy);
  l.f1y = l.normal * uy + shear * (uz * sx - ux * sz);
  l.f1z = l.normal * uz + shear * (ux * sy - uy * sx);
  const double mt = kt * l.twist;
  l.t1x = mt * ux - kb * (l.th2x + 2. * l.th1x);
  l.t1y = mt * uy - kb * (l.th2y + 2. * l.th1y);
  l.t1z = mt * uz - kb * (l.th2z + 2. * l.th1z);
  l.t2x = -mt * ux - kb * (2. * l.th2x + l.th1x);
  l.t2y = -mt * uy - kb * (2. * l.th2y + l.th1y);
  l.t2z = -mt * uz - kb * (2. * l.th2z + l.th1z);
  // The bending moment is linear along the span: (kb/2)(theta2 - theta1) at mid-span (the
  // thesis's section, eq 3.23), -kb (theta2 + 2 theta1) and kb (2 theta2 + theta1) at the ends.
  // The criterion reads the larger of the two sections at the fraction `section` of the
  // half-length from the middle: 0 the middle, 1 the ends (the largest moment of the span).
  const double half = 0.5 * kb, reach = 1.5 * kb * l.section;
  const double mx = half * (l.th2x - l.th1x), my = half * (l.th2y - l.th1y),
               mz = half * (l.th2z - l.th1z);
  const double ax = mx + reach * sx, ay = my + reach * sy, az = mz + reach * sz;
  const double bx = mx - reach * sx, by = my - reach * sy, bz = mz - reach * sz;
  const double moment =
      std::sqrt(std::max(ax * ax + ay * ay + az * az, bx * bx + by * by + bz * bz));
  l.principal = PrincipalStress(moment, l.normal, mt, l.radius);
  l.eTension = 0.5 * l.normal * l.elongation;
  l.eTorsion = 0.5 * mt * l.twist;
  l.eBending = kb * (l.th1x * l.th1x + l.th1y * l.th1y + l.th1z * l.th1z + l.th1x * l.th2x +
                     l.th1y * l.th2y + l.th1z * l.th2z + l.th2x * l.th2x + l.th2y * l.th2y +
                     l.th2z * l.th2z);
}

} // namespace DEM
