#include "GranOO/DEM/StaticSolver.hpp"

#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/RotationMath.hpp"
#include "GranOO/Util/Error.hpp"

#include <Eigen/Sparse>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace DEM {

namespace {

using Vector12 = Eigen::Matrix<double, 12, 1>;

// The generalised reactions of a bond on its two ends: force and torque on element 1, then on
// element 2 (element 2 gets -force1).
Vector12 Reactions(const Eigen::Vector3d& force1, const Eigen::Vector3d& torque1,
                   const Eigen::Vector3d& torque2) {
  Vector12 v;
  v << force1, torque1, -force1, torque2;
  return v;
}

} // namespace

namespace {

// Tangent K = -dR/dx of one bond whose exact form is reactions(p1, q1, p2, q2), by central
// differences with steps hTranslation [m] and hRotation [rad], rotations applied on the left.
template <class Reactions>
StaticSolver::Matrix12 TangentOf(const Reactions& reactions, const Eigen::Vector3d& p1,
                                 const Eigen::Quaterniond& q1, const Eigen::Vector3d& p2,
                                 const Eigen::Quaterniond& q2, double hTranslation,
                                 double hRotation) {
  StaticSolver::Matrix12 tangent;
  for (int j = 0; j < 12; ++j) {
    const int end = j / 6, component = j % 3;
    const bool rotation = (j % 6) >= 3;
    const double h = rotation ? hRotation : hTranslation;
    Vector12 sides[2];
    for (int s = 0; s < 2; ++s) {
      const double sign = s == 0 ? 1. : -1.;
      Eigen::Vector3d a1 = p1, a2 = p2;
      Eigen::Quaterniond b1 = q1, b2 = q2;
      Eigen::Vector3d delta = Eigen::Vector3d::Zero();
      delta[component] = sign * h;
      if (!rotation)
        (end == 0 ? a1 : a2) += delta;
      else if (end == 0)
        b1 = RotationMath::FromRotationVector(delta) * q1;
      else
        b2 = RotationMath::FromRotationVector(delta) * q2;
      sides[s] = reactions(a1, b1, a2, b2);
    }
    tangent.col(j) = -(sides[0] - sides[1]) / (2. * h);
  }
  return tangent;
}

} // namespace

StaticSolver::Matrix12 StaticSolver::BondTangent(const BondArrays& b, std::uint32_t i,
                                                 const Eigen::Vector3d& p1,
                                                 const Eigen::Quaterniond& q1,
                                                 const Eigen::Vector3d& p2,
                                                 const Eigen::Quaterniond& q2,
                                                 double hTranslation, double hRotation) {
  const BondLaw& law = b.laws.Get(b.law[i]);
  const auto reactions = [&](const Eigen::Vector3d& a1, const Eigen::Quaterniond& b1,
                             const Eigen::Vector3d& a2, const Eigen::Quaterniond& b2) {
    const BondResponse r = law.Evaluate(b, i, a1, b1, a2, b2);
    return Reactions(r.force1, r.torque1, r.torque2);
  };
  return TangentOf(reactions, p1, q1, p2, q2, hTranslation, hRotation);
}

namespace {

bool IsLive(const BondArrays& b, std::size_t i) {
  return b.law[i] != BondLawTable::Plain && !b.broken[i];
}

// Union-find root with path halving.
std::uint32_t Root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

} // namespace

StaticSolver::StaticSolver(DiscreteDomain& domain)
    : domain_(domain), linear_(std::make_unique<Linear>()) {
  const ElementArrays& e = domain_.Elements();
  const std::size_t n = e.Size();
  meanRadius_ = n ? std::accumulate(e.radius.begin(), e.radius.end(), 0.) / double(n) : 1.;
  fixedPosition_.assign(n, 0);
  fixedOrientation_.assign(n, 0);
  targetPosition_.assign(n, Eigen::Vector3d::Zero());
  targetOrientation_.assign(n, Eigen::Quaterniond::Identity());
  force_.assign(n, Eigen::Vector3d::Zero());
  torque_.assign(n, Eigen::Vector3d::Zero());
}

void StaticSolver::Prescribe(std::uint32_t i, const Eigen::Vector3d& position,
                             std::uint8_t axes) {
  if (axes == 0 || axes > AllAxes)
    throw Util::Error("StaticSolver::Prescribe: axes must name 1 to 3 of X, Y, Z (bits 1, 2, 4)");
  fixedPosition_[i] = axes;
  targetPosition_[i] = position;
}

void StaticSolver::Prescribe(std::uint32_t i, const Eigen::Vector3d& position,
                             const Eigen::Quaterniond& orientation) {
  Prescribe(i, position);
  fixedOrientation_[i] = 1;
  targetOrientation_[i] = orientation.normalized();
}

void StaticSolver::ReleaseAll() {
  std::fill(fixedPosition_.begin(), fixedPosition_.end(), 0);
  std::fill(fixedOrientation_.begin(), fixedOrientation_.end(), 0);
}

void StaticSolver::SetForce(std::uint32_t i, const Eigen::Vector3d& force) { force_[i] = force; }

void StaticSolver::SetTorque(std::uint32_t i, const Eigen::Vector3d& torque) {
  torque_[i] = torque;
}

void StaticSolver::ClearForces() {
  std::fill(force_.begin(), force_.end(), Eigen::Vector3d::Zero());
  std::fill(torque_.begin(), torque_.end(), Eigen::Vector3d::Zero());
}

void StaticSolver::ApplyPrescribed() {
  ElementArrays& e = domain_.Elements();
  for (std::size_t i = 0; i < e.Size(); ++i) {
    for (int c = 0; c < 3; ++c)
      if (fixedPosition_[i] >> c & 1) e.position.Component(c)[i] = targetPosition_[i][c];
    if (fixedOrientation_[i]) e.orientation.Set(i, targetOrientation_[i]);
  }
}

// Free DOFs: those not prescribed, in the clusters (connected by intact beams) that hold a
// prescribed element. A cluster with none is left in place (counted when loaded).
void StaticSolver::NumberFreeDofs() {
  const std::size_t n = domain_.ElementCount();
  const BondArrays& b = domain_.Bonds();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::size_t i = 0; i < b.Size(); ++i)
    if (IsLive(b, i)) parent[Root(parent, b.first[i])] = Root(parent, b.second[i]);
  // bonded: held by a live bond; turning: one of them resists rotation (a spring does not).
  std::vector<std::uint8_t> anchored(n, 0), bonded(n, 0), turning(n, 0);
  for (std::size_t i = 0; i < b.Size(); ++i) {
    if (!IsLive(b, i)) continue;
    bonded[b.first[i]] = bonded[b.second[i]] = 1;
    if (b.laws.Get(b.law[i]).StableStiffness(b, static_cast<std::uint32_t>(i)).angular > 0.)
      turning[b.first[i]] = turning[b.second[i]] = 1;
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t r = Root(parent, i);
    anchored[r] = anchored[r] || fixedPosition_[i];
  }
  dof_.assign(6 * n, -1);
  freeCount_ = 0;
  unsupportedLoaded_ = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t r = Root(parent, i);
    if (!anchored[r]) { // left in place; a load on it is not transmitted (it would drift away)
      if (force_[i].squaredNorm() > 0. || torque_[i].squaredNorm() > 0.) ++unsupportedLoaded_;
      continue;
    }
    if (!bonded[i]) continue; // a prescribed element whose beams all broke: nothing holds it
    for (int c = 0; c < 3; ++c) {
      if (!(fixedPosition_[i] >> c & 1)) dof_[6 * i + c] = freeCount_++;
      if (!fixedOrientation_[i] && turning[i]) dof_[6 * i + 3 + c] = freeCount_++;
    }
  }
}

// Net generalised force on every DOF (bond reactions + external forces), 6 per element; also
// refreshes the typical bond force F_typ used to scale the residual.
void StaticSolver::EvaluateResidual(std::vector<double>& residual) {
  ElementArrays& e = domain_.Elements();
  e.force.Fill(0.);
  e.torque.Fill(0.);
  BondUpdate::Apply(domain_, {false, false});
  const std::size_t n = e.Size();
  residual.assign(6 * n, 0.);
  double external = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    e.force.Add(i, force_[i]);
    e.torque.Add(i, torque_[i]);
    external = std::max({external, force_[i].norm(), torque_[i].norm() / meanRadius_});
    const Eigen::Vector3d f = e.force.Get(i), t = e.torque.Get(i);
    for (int c = 0; c < 3; ++c) {
      residual[6 * i + c] = f[c];
      residual[6 * i + 3 + c] = t[c];
    }
  }
  ForEachSlidingDof([&](std::size_t i, int c, long) {
    residual[6 * i + c] -= slideStiffness_ * (e.position.Component(c)[i] - targetPosition_[i][c]);
  });
  const BondArrays& b = domain_.Bonds();
  double sum = 0.;
  std::size_t live = 0;
  for (std::size_t i = 0; i < b.Size(); ++i)
    if (IsLive(b, i)) sum += b.force1.Get(i).norm(), ++live;
  forceScale_ = std::max(live ? sum / double(live) : 0., external);
}

// max |net force| / F_typ and max |net torque| / (F_typ r) over the free DOFs. A net force
// below the round-off floor of the bond forces (F_noise, see Solve) counts as zero.
double StaticSolver::ResidualNorm(const std::vector<double>& residual) const {
  if (!(forceScale_ > 0.)) return 0.; // nothing loaded: the placement is the equilibrium
  double worst = 0.;
  for (std::size_t k = 0; k < residual.size(); ++k) {
    if (dof_[k] < 0) continue;
    const double lever = (k % 6) >= 3 ? meanRadius_ : 1.;
    const double excess = std::max(0., std::abs(residual[k]) - noiseForce_ * lever);
    worst = std::max(worst, excess / (forceScale_ * lever));
  }
  return worst;
}

// Round-off floor of a net force: a few hundred ulps of the largest coordinate times the mean
// axial stiffness E S / L0 (a bond force is a stiffness times a difference of coordinates);
// and the sliding springs' stiffness, a fraction of that mean.
void StaticSolver::EstimateFloors() {
  const ElementArrays& e = domain_.Elements();
  const BondArrays& b = domain_.Bonds();
  double extent = 0., stiffness = 0.;
  std::size_t live = 0;
  for (std::size_t i = 0; i < e.Size(); ++i) extent = std::max(extent, e.position.Get(i).norm());
  for (std::size_t i = 0; i < b.Size(); ++i)
    if (IsLive(b, i)) stiffness += b.laws.Get(b.law[i]).StableStiffness(b, i).linear, ++live;
  noiseForce_ = live ? 256. * std::numeric_limits<double>::epsilon() * extent * stiffness /
                           double(live)
                     : 0.;
  slideStiffness_ = live ? SlideStiffnessRatio * stiffness / double(live) : 0.;
}

// The free components of partly prescribed elements (a face on a frictionless plate).
template <class Visit>
void StaticSolver::ForEachSlidingDof(const Visit& visit) const {
  for (std::size_t i = 0; i < fixedPosition_.size(); ++i) {
    if (fixedPosition_[i] == 0 || fixedPosition_[i] == AllAxes) continue;
    for (int c = 0; c < 3; ++c)
      if (!(fixedPosition_[i] >> c & 1) && dof_[6 * i + c] >= 0) visit(i, c, dof_[6 * i + c]);
  }
}

// x <- x + fraction * step (step in the scaled DOFs: rotations times the mean radius).
void StaticSolver::Advance(const Eigen::VectorXd& step, double fraction) {
  ElementArrays& e = domain_.Elements();
  for (std::size_t i = 0; i < e.Size(); ++i) {
    Eigen::Vector3d u = Eigen::Vector3d::Zero(), theta = Eigen::Vector3d::Zero();
    bool moves = false, turns = false;
    for (int c = 0; c < 3; ++c) {
      if (const long d = dof_[6 * i + c]; d >= 0) u[c] = fraction * step[d], moves = true;
      if (const long d = dof_[6 * i + 3 + c]; d >= 0)
        theta[c] = fraction * step[d] / meanRadius_, turns = true;
    }
    if (moves) e.position.Add(i, u);
    if (turns) // exact rotation update: q <- exp(theta) q
      e.orientation.Set(i, (RotationMath::FromRotationVector(theta) * e.orientation.Get(i))
                               .normalized());
  }
}

// The linear algebra of the Newton steps: the assembled tangent over the free DOFs and its
// solvers. The incomplete Cholesky factor preconditions CG; it is kept from solve to solve
// while the DOF numbering stays the same (a few broken beams barely change the matrix).
struct StaticSolver::Linear {
  using Matrix = Eigen::SparseMatrix<double>;
  Matrix stiffness;
  Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> preconditioner;
  std::vector<long> preconditionedDofs; // the numbering the preconditioner was built for
  bool preconditionerValid = false;

  void Precondition(const std::vector<long>& dofs) {
    preconditioner.compute(stiffness);
    preconditionerValid = preconditioner.info() == Eigen::Success;
    preconditionedDofs = dofs;
  }

  // Preconditioned conjugate gradients, from x = 0, to ||r|| <= eta ||b||. False when it did
  // not converge in maxIterations or met a non-positive curvature.
  bool ConjugateGradient(const Eigen::VectorXd& b, double eta, int maxIterations,
                         Eigen::VectorXd& x) const {
    x.setZero(b.size());
    Eigen::VectorXd r = b, z = preconditioner.solve(r), p = z, q(b.size());
    double rz = r.dot(z);
    const double target = eta * b.norm();
    for (int k = 0; k < maxIterations; ++k) {
      if (r.norm() <= target) return true;
      q.noalias() = stiffness * p;
      const double curvature = p.dot(q);
      if (!(curvature > 0.)) return false;
      const double alpha = rz / curvature;
      x += alpha * p;
      r -= alpha * q;
      z = preconditioner.solve(r);
      const double rzNext = r.dot(z);
      p = z + (rzNext / rz) * p;
      rz = rzNext;
    }
    return r.norm() <= target;
  }

  Eigen::VectorXd Direct(const Eigen::VectorXd& b) const {
    Eigen::SimplicialLDLT<Matrix> ldlt(stiffness);
    if (ldlt.info() != Eigen::Success)
      throw Util::Error("StaticSolver: the stiffness matrix is singular", {},
                        "the supports must hold every bonded cluster against rigid motion "
                        "(clamp a face: positions and orientations)");
    return ldlt.solve(b);
  }
};

StaticSolver::~StaticSolver() = default;

// Calls add(row, column, value) for the entries of beam i's tangent block among the free DOFs,
// in the scaled DOFs (rotation DOFs are r theta), symmetrised; false if it touches none.
template <class Add>
bool StaticSolver::ForEachTangentEntry(std::size_t i, const Options& options,
                                       const Add& add) const {
  const ElementArrays& e = domain_.Elements();
  const BondArrays& b = domain_.Bonds();
  const std::uint32_t i1 = b.first[i], i2 = b.second[i];
  std::array<long, 12> index;
  bool any = false;
  for (int j = 0; j < 12; ++j) {
    index[j] = dof_[6 * (j < 6 ? i1 : i2) + j % 6];
    any = any || index[j] >= 0;
  }
  if (!any) return false;
  const Eigen::Vector3d p1 = e.position.Get(i1);
  const Matrix12 k = BondTangent(b, static_cast<std::uint32_t>(i), p1, e.orientation.Get(i1),
                                 p1 + e.Separation(i1, i2), e.orientation.Get(i2),
                                 options.translationStep * meanRadius_, options.rotationStep);
  for (int r = 0; r < 12; ++r) {
    if (index[r] < 0) continue;
    const double sr = (r % 6) >= 3 ? 1. / meanRadius_ : 1.;
    for (int c = 0; c < 12; ++c) {
      if (index[c] < 0) continue;
      const double sc = (c % 6) >= 3 ? 1. / meanRadius_ : 1.;
      add(index[r], index[c], 0.5 * (k(r, c) + k(c, r)) * sr * sc);
    }
  }
  return true;
}

// The tangent of every intact beam touching a free DOF into linear_->stiffness.
void StaticSolver::AssembleTangent(const Options& options) {
  const BondArrays& b = domain_.Bonds();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(144 * b.Size());
  inTangent_.assign(b.Size(), 0);
  for (std::size_t i = 0; i < b.Size(); ++i)
    if (IsLive(b, i))
      inTangent_[i] = ForEachTangentEntry(i, options, [&](long r, long c, double v) {
        triplets.emplace_back(r, c, v);
      });
  // A diagonal shift of 1e-10 of the mean diagonal keeps a residual mechanism (a fragment
  // hanging from one element whose orientation is free) solvable; the residual being exact, it
  // changes the convergence rate only.
  double trace = 0.;
  for (const Eigen::Triplet<double>& t : triplets)
    if (t.row() == t.col()) trace += t.value();
  const double shift = 1e-10 * trace / double(std::max(1L, freeCount_));
  for (long d = 0; d < freeCount_; ++d) triplets.emplace_back(d, d, shift);
  ForEachSlidingDof([&](std::size_t, int, long d) { triplets.emplace_back(d, d, slideStiffness_); });
  linear_->stiffness.resize(freeCount_, freeCount_);
  linear_->stiffness.setFromTriplets(triplets.begin(), triplets.end());
  tangentDofs_ = dof_;
}

// Whether the tangent of the last solve can serve again: same DOF numbering; the beams broken
// since are taken out of it (their blocks at the current placement subtracted), so the solves
// of a rupture run assemble the matrix once.
bool StaticSolver::UpdateTangentForBreaks(const Options& options) {
  if (tangentDofs_ != dof_ || inTangent_.size() != domain_.BondCount()) return false;
  const BondArrays& b = domain_.Bonds();
  Linear::Matrix& k = linear_->stiffness;
  for (std::size_t i = 0; i < b.Size(); ++i) {
    if (!inTangent_[i] || !b.broken[i]) continue;
    ForEachTangentEntry(i, options, [&](long r, long c, double v) { k.coeffRef(r, c) -= v; });
    inTangent_[i] = 0;
  }
  return true;
}

// Solves K step = rhs to a relative accuracy eta: preconditioned CG (the preconditioner
// rebuilt when stale or when CG fails with it), or the direct LDLT.
Eigen::VectorXd StaticSolver::SolveLinear(const Eigen::VectorXd& rhs, double eta,
                                          const Options& options) {
  Linear& l = *linear_;
  if (options.linearSolver == LinearSolver::Direct) return l.Direct(rhs);
  Eigen::VectorXd step;
  const bool fresh = !l.preconditionerValid || l.preconditionedDofs != dof_;
  if (fresh) l.Precondition(dof_);
  if (l.preconditionerValid && l.ConjugateGradient(rhs, eta, options.maxLinearIterations, step))
    return step;
  if (!fresh) { // a stale preconditioner: rebuild it once
    l.Precondition(dof_);
    if (l.preconditionerValid && l.ConjugateGradient(rhs, eta, options.maxLinearIterations, step))
      return step;
  }
  return l.Direct(rhs); // CG cannot: the direct solver decides (or reports a singular matrix)
}

StaticSolver::Result StaticSolver::Solve(const Options& options) {
  ApplyPrescribed();
  NumberFreeDofs();
  EstimateFloors();
  Result result;
  std::vector<double> residual;
  EvaluateResidual(residual);
  result.residual = ResidualNorm(residual);
  bool tangentCurrent = freeCount_ > 0 && UpdateTangentForBreaks(options);
  while (result.residual > options.tolerance && result.iterations < options.maxIterations &&
         freeCount_ > 0) {
    // Modified Newton: the tangent of the first iteration is kept while it reduces the
    // residual tenfold per iteration (the tests are nearly linear).
    if (!tangentCurrent) AssembleTangent(options);
    Eigen::VectorXd rhs(freeCount_);
    for (std::size_t k = 0; k < residual.size(); ++k)
      if (dof_[k] >= 0) rhs[dof_[k]] = residual[k] * ((k % 6) >= 3 ? 1. / meanRadius_ : 1.);
    // Inexact Newton: solve only as accurately as the tolerance needs.
    const double eta = std::clamp(1e-2 * options.tolerance / result.residual, 1e-12, 1e-2);
    const Eigen::VectorXd step = SolveLinear(rhs, eta, options);
    if (!step.allFinite())
      throw Util::Error("StaticSolver: the Newton step is not finite", {},
                        "the supports must hold every bonded cluster against rigid motion");
    // Backtracking: halve the step while the residual grows.
    const double previous = result.residual;
    double fraction = 1.;
    Advance(step, fraction);
    EvaluateResidual(residual);
    result.residual = ResidualNorm(residual);
    for (int halving = 0; halving < 6 && result.residual > previous; ++halving) {
      Advance(step, -0.5 * fraction);
      fraction *= 0.5;
      EvaluateResidual(residual);
      result.residual = ResidualNorm(residual);
    }
    tangentCurrent = result.residual < 0.1 * previous;
    ++result.iterations;
  }
  result.converged = result.residual <= options.tolerance;
  result.unsupportedLoaded = unsupportedLoaded_;
  return result;
}

Eigen::Vector3d StaticSolver::BondForceOn(const std::vector<std::uint32_t>& elements) const {
  const ElementArrays& e = domain_.Elements();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::uint32_t i : elements) sum += e.force.Get(i) - force_[i];
  return sum;
}

Eigen::Vector3d StaticSolver::BondMomentOn(const std::vector<std::uint32_t>& elements,
                                           const Eigen::Vector3d& o) const {
  const ElementArrays& e = domain_.Elements();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::uint32_t i : elements)
    sum += (e.torque.Get(i) - torque_[i]) + (e.position.Get(i) - o).cross(e.force.Get(i) - force_[i]);
  return sum;
}

} // namespace DEM
