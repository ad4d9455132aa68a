#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <vector>

namespace DEM {

// Static equilibrium of a bonded sample (our alternative to dynamic relaxation for the
// quasi-static tests of thesis §3.4.1, see docs/decisions.md "Static solver"): finds the
// placement where the exact bond reactions (BondUpdate, i.e. each law's exact form; beams:
// thesis eq C.31) balance the external forces, with some elements' placements imposed.
//
// Newton iterations, 6 DOF per element (displacement, small rotation vector applied on the
// left: q <- exp(dtheta) q). The tangent of each bond is its 12x12 block obtained by central
// finite differences of BondLaw::Evaluate with respect to the two ends' DOFs, assembled into
// an Eigen sparse matrix over the free DOFs (prescribed DOFs are eliminated) and symmetrised;
// the rotational DOFs are scaled by the mean element radius so that the matrix is well
// conditioned. The linear systems are solved by preconditioned CG (or SimplicialLDLT). The residual is
// always the exact one, so the symmetrisation only affects the convergence rate, not the
// solution. Elements of a cluster that holds no prescribed element (fragments after fracture,
// unbonded "rattlers" of a cooked sample) keep their placement; a load on such a cluster is not
// transmitted (in a dynamic run it would drift away with its load) and is counted in Result.
//
// Every bond with a law carries load through its law's exact form (BondLaw::Evaluate; plain
// bonds are ignored); an element's rotation is free only where one of its bonds resists
// rotation (a spring does not). Contacts are not computed, as in the thesis's calibration
// tests (thesis §3.3.5).
class StaticSolver {
public:
  enum class LinearSolver { ConjugateGradient, Direct };
  struct Options {
    // Newton steps by CG preconditioned with an incomplete Cholesky factor (to the accuracy
    // the tolerance needs), or by the SimplicialLDLT factorisation.
    LinearSolver linearSolver = LinearSolver::ConjugateGradient;
    int maxLinearIterations = 3000;
    double tolerance = 1e-7; // on max |net force| / F_typ and max |net torque| / (F_typ r)
    int maxIterations = 40;
    double translationStep = 1e-6; // finite-difference step, fraction of the mean radius r
    double rotationStep = 1e-6;    // finite-difference step, rad
  };
  struct Result {
    int iterations = 0;   // Newton iterations done
    double residual = 0.; // final scaled residual
    bool converged = false;
    std::size_t unsupportedLoaded = 0; // loaded elements in clusters without support
  };

  explicit StaticSolver(DiscreteDomain& domain);
  ~StaticSolver();
  StaticSolver(const StaticSolver&) = delete;
  StaticSolver& operator=(const StaticSolver&) = delete;

  // Imposed placement of element i: position only (orientation free), or both. `axes` (bits
  // X = 1, Y = 2, Z = 4) names the position components imposed; the others stay free (a
  // face pulled through a rigid plate that lets it contract: X only).
  static constexpr std::uint8_t AllAxes = 7;
  void Prescribe(std::uint32_t i, const Eigen::Vector3d& position, std::uint8_t axes = AllAxes);
  void Prescribe(std::uint32_t i, const Eigen::Vector3d& position,
                 const Eigen::Quaterniond& orientation);
  void ReleaseAll(); // forget every prescription
  // External force and torque on element i (replace the previous ones).
  void SetForce(std::uint32_t i, const Eigen::Vector3d& force);
  void SetTorque(std::uint32_t i, const Eigen::Vector3d& torque);
  void ClearForces(); // forces and torques

  // Places the prescribed elements, then iterates to equilibrium. Afterwards the domain's force
  // and torque arrays hold the bond reactions plus the external forces (about zero on free DOFs;
  // minus the support reaction on prescribed ones, as after ApplyBoundaryCondition), and the
  // bonds' last responses (axial force, stress ratio) are those of the equilibrium. Throws
  // Util::Error when the system is singular (a mechanism).
  Result Solve(const Options& options);

  // Sum of the bond reactions on a set of elements at the last evaluation: the force the
  // supports exert on them is minus this.
  Eigen::Vector3d BondForceOn(const std::vector<std::uint32_t>& elements) const;
  // Moment of the bond reactions on a set about point o (torques plus (x - o) x f).
  Eigen::Vector3d BondMomentOn(const std::vector<std::uint32_t>& elements,
                               const Eigen::Vector3d& o) const;
  double MeanRadius() const { return meanRadius_; }
  // The free components of a partly prescribed element are tied to their prescribed placement
  // by a spring of this fraction of the mean axial beam stiffness: two faces on frictionless
  // plates leave the sample free to slide sideways and turn about the axis (a mechanism the
  // linear solver cannot resolve); at 1e-4 the spring changes the reactions by ~1e-4.
  static constexpr double SlideStiffnessRatio = 1e-4;

  // Tangent stiffness K = -dR/dx of bond i, R = (force 1, torque 1, force 2, torque 2) and
  // x = (displacement 1, rotation 1, displacement 2, rotation 2), rotations applied on the
  // left, by central differences of its law's exact form (BondLaw::Evaluate) with steps
  // hTranslation [m] and hRotation [rad].
  using Matrix12 = Eigen::Matrix<double, 12, 12>;
  static Matrix12 BondTangent(const BondArrays& bonds, std::uint32_t i, const Eigen::Vector3d& p1,
                              const Eigen::Quaterniond& q1, const Eigen::Vector3d& p2,
                              const Eigen::Quaterniond& q2, double hTranslation,
                              double hRotation);

private:
  void EvaluateResidual(std::vector<double>& residual);
  double ResidualNorm(const std::vector<double>& residual) const;
  void EstimateFloors();
  void NumberFreeDofs();
  void ApplyPrescribed();
  void Advance(const Eigen::VectorXd& step, double fraction);
  void AssembleTangent(const Options& options);
  bool UpdateTangentForBreaks(const Options& options);
  template <class Visit>
  void ForEachSlidingDof(const Visit& visit) const; // visit(element, component, dof)
  template <class Add>
  bool ForEachTangentEntry(std::size_t bond, const Options& options, const Add& add) const;
  Eigen::VectorXd SolveLinear(const Eigen::VectorXd& rhs, double eta, const Options& options);
  struct Linear;

  DiscreteDomain& domain_;
  double meanRadius_ = 0.;
  std::vector<std::uint8_t> fixedPosition_, fixedOrientation_; // axes bits; 0 or 1
  std::vector<Eigen::Vector3d> targetPosition_;
  std::vector<Eigen::Quaterniond> targetOrientation_;
  std::vector<Eigen::Vector3d> force_, torque_;
  std::vector<long> dof_; // 6 per element: index among the free DOFs, or -1
  long freeCount_ = 0;
  std::size_t unsupportedLoaded_ = 0;
  double forceScale_ = 1.; // F_typ: mean bond force, or the largest external force
  double noiseForce_ = 0.; // F_noise: round-off floor of a net force
  double slideStiffness_ = 0.;
  std::unique_ptr<Linear> linear_;
  std::vector<std::uint8_t> inTangent_; // per bond: its block is in the stored tangent
  std::vector<long> tangentDofs_;       // the DOF numbering of the stored tangent
};

} // namespace DEM
