#pragma once

#include "Container.hpp"
#include "NeighbourList.hpp"
#include "Packing.hpp"

#include <vector>

// Explicit dynamics of frictionless spheres in a Container, in the reduced units of Packing.
//
// Contact law (element-element and element-wall): linear spring with normal viscous damping,
// F = k delta + c d(delta)/dt, delta the overlap, clamped to F >= 0 (no attraction), with
// c = 2 zeta sqrt(k m*) (m* = m1 m2 / (m1 + m2), with sqrt(m*) taken as (sqrt m1 + sqrt m2) /
// (2 sqrt 2); m* = m against a wall). Only the shear wall has
// tangential friction: F_t = -min(mu F, c |v_t|) v_t / |v_t|, v_t the element's velocity
// relative to the wall. A background drag -gamma m v damps the motion (gamma set by the
// protocol). Rotations are not integrated (frictionless spheres; the shear wall's tangential
// force is applied at the centre).
//
// Integration: leapfrog (the kick-drift form of velocity Verlet) with a fixed step
// dt = timeStepFactor sqrt(m_min / k); damping forces use the half-step velocities.
// Minimisation mode (SetMinimiser(true)): FIRE (Bitzek et al. 2006, with the FIRE 2.0 restart
// of Guenole et al. 2020), the same kick-drift step without drag, velocities mixed towards the
// forces, the step grown while the power F.v stays positive and the motion stopped when it
// turns negative; the pressure wall is one more degree of freedom and the viscous forces are
// left out. It brings the packing to the nearest mechanical equilibrium (a local minimum of the
// elastic energy plus the pressure's work).
// Hot loops run over fixed chunks of elements (OpenMP when the sample is large); every sum is
// made per chunk then added in chunk order, so the result does not depend on the thread count.
class CompactionEngine {
public:
  struct Parameters {
    double stiffness = 1.;       // k, element-element and element-wall [reduced]
    double dampingRatio = 0.3;   // zeta of the normal damping (restitution ~0.37)
    double wallFriction = 0.5;   // mu on the shear wall
    double timeStepFactor = 0.2; // dt / sqrt(m_min / k)
    double skin = 0.3;           // Verlet skin [mean radii]
  };
  // Figures of the last step.
  struct Measures {
    double kinetic = 0.;   // elements and free wall
    double potential = 0.; // 1/2 k delta^2 over contacts and walls
    double virial = 0.;    // sum over contacts of F . (c2 - c1)
    double contacts = 0.;  // overlapping element pairs
    double forceLo = 0., forceHi = 0., forceLateral = 0.; // normal wall loads
    double maxOverlap = 0., overlapSum = 0.;
    double power = 0., velocity2 = 0., force2 = 0.; // F.v, |v|^2, |F|^2 (elements)
  };

  CompactionEngine(Packing& packing, Container& container, const Parameters& parameters);

  void SetRadiusScale(double scale);
  double RadiusScale() const { return scale_; }
  void SetDrag(double gamma) { drag_ = gamma; }
  void SetMinimiser(bool on);
  // Residual of the equilibrium: rms net force on the elements over the mean contact force
  // k x mean overlap (FIRE's convergence measure).
  double ForceResidual() const;
  double Drag() const { return drag_; }

  void Step();
  // FIRE minimisation until ForceResidual() < tolerance (and, with a free pressure wall, its
  // net force below tolerance x its load) or maxSteps; returns whether it converged.
  bool Minimise(double tolerance, long maxSteps);
  // Damped dynamics (drag gamma) until kinetic / potential energy is below kineticRatio,
  // checked every checkInterval, for at most maxTime: FIRE restarts (stops everything)
  // whenever the power turns negative somewhere, which is slow from an agitated state.
  void Settle(double gamma, double kineticRatio, double checkInterval, double maxTime);
  const Measures& Last() const { return last_; }
  double TimeStep() const { return dt_; }
  double Time() const { return time_; }
  long Steps() const { return steps_; }
  // Mean normal stress on all the walls, and the virial pressure of the contacts over the
  // container's volume.
  double WallPressure() const;
  double VirialPressure() const;
  double KineticRatio() const {
    return last_.potential > 0. ? last_.kinetic / last_.potential : 1e300;
  }
  double MeanOverlap() const { return last_.contacts > 0. ? last_.overlapSum / last_.contacts : 0.; }

  const NeighbourList& Neighbours() const { return list_; }
  double DetectionSeconds() const { return detectionSeconds_; }
  double ForceSeconds() const { return forceSeconds_; }

private:
  void Wrap();
  void Rebuild();
  void ComputeForces();
  void Integrate();

  Packing& p_;
  Container& c_;
  Parameters par_;
  NeighbourList list_;
  std::vector<double> wallDamping_, sqrtMass_;
  double scale_ = 1., drag_ = 0., dt_ = 0., dt0_ = 0., time_ = 0., baseRadiusMax_ = 0.;
  // FIRE state
  bool fire_ = false;
  double alpha_ = 0.1;
  long positive_ = 0;
  double buildScale_ = 1.;
  long steps_ = 0;
  bool rebuild_ = true;
  Measures last_;

  static constexpr long Chunk = 256;
  struct Partial {
    double kinetic, potential, virial, contacts, forceLo, forceHi, forceLateral, maxOverlap,
        overlapSum, displacement2, power, velocity2, force2;
  };
  std::vector<Partial> partial_;
  double detectionSeconds_ = 0., forceSeconds_ = 0.;
};
