#pragma once

#include "GranOO/DEM/RotationMath.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace DEM {

// Euler-Bernoulli beam clamped at two element centres (SPEC §4). The law is a pure function of
// the two ends' current placement, the bond's rest geometry and its stiffness.
//
// Kinematics (our answer to GAP-5 and the thesis's small-angle extraction, see
// docs/decisions.md): each end stores, in its element's body frame, the bond axis and one
// orthogonal reference direction at rest. The bending rotation of end k is the exact rotation
// vector taking the current chord u onto the end's axis; the twist is the signed angle between
// the two ends' reference directions once both are carried onto the plane orthogonal to u by the
// shortest arc. All of this is invariant under any rigid motion of the pair.
struct BeamStiffness {
  double axial = 0.;   // E S / L0
  double bending = 0.; // 2 E I / L0
  double shear = 0.;   // 6 E I / L0^2 (transverse stiffness scale, used by the time step)
  double torsion = 0.; // G Io / L0
  double radius = 0.;  // beam radius r_mu
  double area = 0.;    // S = pi r^2
  double inertia = 0.; // I = pi r^4 / 4
  double polar = 0.;   // Io = 2 I
  double failureStress = 0.;

  // SPEC §4.2 section properties and eq 3.13 for G.
  static BeamStiffness From(double youngModulus, double poissonRatio, double beamRadius,
                            double restLength, double failureStress) {
    BeamStiffness k;
    const double shearModulus = youngModulus / (2. * (1. + poissonRatio)); // eq 3.13
    k.radius = beamRadius;
    k.area = M_PI * beamRadius * beamRadius;
    k.inertia = M_PI * std::pow(beamRadius, 4) / 4.; // = pi d^4 / 64
    k.polar = 2. * k.inertia;
    k.axial = youngModulus * k.area / restLength;
    k.bending = 2. * youngModulus * k.inertia / restLength;
    k.shear = 6. * youngModulus * k.inertia / (restLength * restLength);
    k.torsion = shearModulus * k.polar / restLength;
    k.failureStress = failureStress;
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
};

struct BeamLaw {
  static BeamResponse Evaluate(const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1,
                               const Eigen::Vector3d& p2, const Eigen::Quaterniond& q2,
                               const BeamRest& rest, const BeamStiffness& k) {
    BeamResponse r;
    const Eigen::Vector3d d = p2 - p1;
    const double length = d.norm();
    const Eigen::Vector3d u = d / length; // X axis of the working frame F (SPEC §4.3)
    const Eigen::Vector3d a1 = q1 * rest.axis1;
    const Eigen::Vector3d a2 = -(q2 * rest.axis2); // end 2's axis, oriented from 1 towards 2
    r.theta1 = RotationMath::RotationVectorFromTo(u, a1);
    r.theta2 = RotationMath::RotationVectorFromTo(u, a2);
    const Eigen::Vector3d e1 = RotationMath::TransportOrthogonal(q1 * rest.reference1, a1, u);
    const Eigen::Vector3d e2 = RotationMath::TransportOrthogonal(q2 * rest.reference2, a2, u);
    r.twist = RotationMath::SignedAngleAbout(e1, e2, u);
    r.elongation = length - rest.length;
    r.axialForce = k.axial * r.elongation;
    // SPEC eq C.31 in vector form: the Y/Z components of (theta2 + theta1) map to the
    // transverse force through u x (.), those of (theta2 + 2 theta1) to the bending torque.
    // The transverse factor 6EI/L0^2 is written 6EI/(L0 L) = 3 bending / L with the current
    // length L, so that the torques balance the force couple exactly (angular momentum is
    // conserved to round-off); the two differ by the strain, see docs/decisions.md.
    const Eigen::Vector3d thetaSum = r.theta1 + r.theta2;
    r.force1 = r.axialForce * u + (3. * k.bending / length) * u.cross(thetaSum);
    r.torque1 = (k.torsion * r.twist) * u - k.bending * (r.theta2 + 2. * r.theta1);
    r.torque2 = (-k.torsion * r.twist) * u - k.bending * (2. * r.theta2 + r.theta1);
    return r;
  }

  // Maximum principal stress at mid-span, SPEC eqs 3.21 and 3.23 with the GAP-7 decisions:
  // mid-span bending moment (1/2)|M1 - M2| restricted to bending = (E I / L)|theta2 - theta1|,
  // tau = torsional shear |Mx| r / Io, only tension can break (sigma_I >= 0 always; see docs).
  static double PrincipalStress(const BeamResponse& r, const BeamStiffness& k) {
    const double midMoment = 0.5 * k.bending * (r.theta2 - r.theta1).norm();
    const double sigma = midMoment * k.radius / k.inertia + r.axialForce / k.area;
    const double tau = std::abs(k.torsion * r.twist) * k.radius / k.polar;
    return 0.5 * (sigma + std::sqrt(sigma * sigma + 4. * tau * tau));
  }

  // Strain energies by mode of the linear beam (closed forms of SPEC §6.3's cross-check):
  // tension 1/2 EA dL^2/L, torsion 1/2 G Io phi^2/L, bending (2EI/L)(t1^2 + t1.t2 + t2^2).
  struct Energy {
    double tension = 0., bending = 0., torsion = 0.;
  };
  static Energy StrainEnergy(const BeamResponse& r, const BeamStiffness& k) {
    Energy e;
    e.tension = 0.5 * k.axial * r.elongation * r.elongation;
    e.torsion = 0.5 * k.torsion * r.twist * r.twist;
    e.bending =
        k.bending * (r.theta1.squaredNorm() + r.theta1.dot(r.theta2) + r.theta2.squaredNorm());
    return e;
  }
};

} // namespace DEM
