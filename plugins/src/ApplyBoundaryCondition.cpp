// ApplyBoundaryCondition (ApplyBoundaryCondition3D): imposes every <BoundaryCondition> of the
// input on the elements of its set (thesis Appendix B.7):
//
//   x = c0 + R(t) (x0 - c0) + d(t),     q = R(t) q0
//
// x0, q0 are the reference (initial) placement of each element and c0 the centroid of the set's
// reference positions, so a rotation turns the face as a rigid body about its own centre
// (Appendices F-G, GAP-26). R is the normalised <Quaternion3D> or the rotation vector
// <Rotation3D>; without either only the positions are imposed and orientations stay free.
// Velocities become (x_new - x_old)/dt, angular velocities the rotation vector of
// q_new q_old^-1 over dt, and the accelerations are zeroed.
//
// Time: the plugin runs after the integrators, which have just produced the placement of step
// n+1, so d and R are evaluated at iteration n+1 and time domain.time + domain.timeStep.
// The integrators have also summed the kinetic energy (eq D.8) with the velocities they
// computed for the prescribed elements; it is summed again from the imposed velocities (one
// pass; a correction by difference would cancel catastrophically once the free motion has died
// out), so that the Energy sensor and Check see the motion that actually happens.
//
// Reaction work (thesis eq D.3): the support holding an element against the force f it received
// this step (the force array, at the placement x_n imposed by the previous call) exerts
// R = -f (its acceleration is imposed, so the element transmits f to the support). Its work is
// integrated by the trapezoidal rule between calls, W += 1/2 (R_{n-1} + R_n) . (x_n - x_{n-1}),
// and likewise with the torques and rotation increments when the rotation is imposed; it is
// added to domain.energy.externalWork.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/RotationMath.hpp"

#include <cmath>

namespace Plugins {
namespace {

class ApplyBoundaryCondition final : public DEM::PlugIn {
public:
  void Init(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::ElementArrays& e = domain.Elements();
    conditions_.clear();
    rotates_ = false;
    for (const DEM::BoundaryConditionInput& input : problem.BoundaryConditions()) {
      Condition c;
      c.input = &input;
      c.rotates = input.quaternion.has_value() || input.rotationVector.has_value();
      for (int a = 0; a < 3; ++a) c.imposed[a] = input.prescribedAxes >> a & 1;
      c.turnsOrientations = c.rotates && input.prescribedAxes == 7; // free components: free orientations
      const std::vector<std::uint32_t> elements = ElementIndices(domain, input.setId);
      if (elements.empty())
        throw Util::Error("the element set '" + input.setId + "' of BoundaryCondition '" +
                              input.id + "' is empty",
                          {}, "check the set Id against the sample's sets");
      c.centroid.setZero();
      for (std::uint32_t i : elements) c.centroid += e.initialPosition.Get(i);
      c.centroid /= static_cast<double>(elements.size());
      for (std::uint32_t i : elements) {
        Prescribed p;
        p.index = i;
        p.position = p.positionAtReaction = e.position.Get(i);
        p.orientation = p.orientationAtReaction = e.orientation.Get(i);
        c.elements.push_back(p);
      }
      c.stateIteration = domain.iteration;
      rotates_ = rotates_ || c.turnsOrientations;
      conditions_.push_back(std::move(c));
    }
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    DEM::ElementArrays& e = domain.Elements();
    const std::int64_t iteration = domain.iteration + 1; // the state being prepared
    const double time = domain.time + domain.timeStep;
    const auto value = [&](const DEM::ScalarInput& s) {
      return s.function ? s.function->ValueAt(iteration, time) : s.constant;
    };
    for (Condition& c : conditions_) {
      const DEM::BoundaryConditionInput& input = *c.input;
      const Eigen::Vector3d d(value(input.displacement[0]), value(input.displacement[1]),
                              value(input.displacement[2]));
      const Eigen::Quaterniond rotation = Rotation(input, value, iteration);
      const double elapsed = static_cast<double>(iteration - c.stateIteration) * domain.timeStep;
      const double rate = elapsed > 0. ? 1. / elapsed : 0.;
      double work = 0.;
      for (Prescribed& p : c.elements) {
        const std::uint32_t i = p.index;
        // Reaction work over the last increment (trapezoid), then the new increment starts.
        // Only the imposed components carry a support reaction; free ones keep the state the
        // integrator gave them.
        const Eigen::Vector3d reaction = -e.force.Get(i).cwiseProduct(c.imposed);
        if (c.started) work += 0.5 * (p.reaction + reaction).dot(p.position - p.positionAtReaction);
        p.reaction = reaction;
        p.positionAtReaction = p.position;

        const Eigen::Vector3d x0 = e.initialPosition.Get(i);
        const Eigen::Vector3d x =
            c.rotates ? Eigen::Vector3d(c.centroid + rotation * (x0 - c.centroid) + d)
                      : Eigen::Vector3d(x0 + d);
        const Eigen::Vector3d free = Eigen::Vector3d::Ones() - c.imposed;
        e.velocity.Set(i, (x - p.position).cwiseProduct(c.imposed) * rate +
                              e.velocity.Get(i).cwiseProduct(free));
        e.position.Set(i, x.cwiseProduct(c.imposed) + e.position.Get(i).cwiseProduct(free));
        e.acceleration.Set(i, e.acceleration.Get(i).cwiseProduct(free));
        p.position = e.position.Get(i);

        if (!c.turnsOrientations) continue;
        const Eigen::Vector3d reactionTorque = -e.torque.Get(i);
        if (c.started) {
          const Eigen::Vector3d turn =
              RotationVector(p.orientation * p.orientationAtReaction.conjugate());
          work += 0.5 * (p.reactionTorque + reactionTorque).dot(turn);
        }
        p.reactionTorque = reactionTorque;
        p.orientationAtReaction = p.orientation;

        const Eigen::Quaterniond q = (rotation * e.initialOrientation.Get(i)).normalized();
        e.angularVelocity.Set(i, RotationVector(q * p.orientation.conjugate()) * rate);
        e.orientation.Set(i, q);
        e.angularAcceleration.Set(i, Eigen::Vector3d::Zero());
        p.orientation = q;
      }
      domain.energy.externalWork += work;
      c.started = true;
      c.stateIteration = iteration;
    }
    if (!conditions_.empty()) RefreshKineticEnergy(domain);
  }

  // Per condition: the prescribed elements with their last placements and reactions (the
  // reaction work's trapezoid needs them), the reference centroid and the clock of the state.
  void SaveState(DEM::StateRecord& state) const override {
    for (std::size_t j = 0; j < conditions_.size(); ++j) {
      const Condition& c = conditions_[j];
      const std::string key = "condition" + std::to_string(j);
      std::vector<std::int64_t> indices;
      std::vector<double> values;
      for (const Prescribed& p : c.elements) {
        indices.push_back(p.index);
        for (const Eigen::Vector3d* v : {&p.position, &p.positionAtReaction, &p.reaction,
                                         &p.reactionTorque})
          values.insert(values.end(), v->data(), v->data() + 3);
        for (const Eigen::Quaterniond* q : {&p.orientation, &p.orientationAtReaction})
          values.insert(values.end(), q->coeffs().data(), q->coeffs().data() + 4);
      }
      state.Put(key + ".elements", std::move(indices));
      state.Put(key + ".state", std::move(values));
      state.Put(key + ".centroid", std::vector<double>(c.centroid.data(), c.centroid.data() + 3));
      state.Put(key + ".clock", std::vector<std::int64_t>{c.stateIteration, c.started ? 1 : 0});
    }
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    Init(problem);
    for (std::size_t j = 0; j < conditions_.size(); ++j) {
      Condition& c = conditions_[j];
      const std::string key = "condition" + std::to_string(j);
      const std::vector<std::int64_t>& indices = state.Integers(key + ".elements");
      const std::vector<double>& values = state.Doubles(key + ".state");
      const std::vector<double>& centroid = state.Doubles(key + ".centroid");
      const std::vector<std::int64_t>& clock = state.Integers(key + ".clock");
      if (values.size() != 20 * indices.size() || centroid.size() != 3 || clock.size() != 2)
        throw Util::Error("the saved state of BoundaryCondition '" + c.input->id +
                          "' is inconsistent");
      c.elements.assign(indices.size(), Prescribed{});
      const double* v = values.data();
      for (std::size_t k = 0; k < indices.size(); ++k, v += 20) {
        Prescribed& p = c.elements[k];
        p.index = static_cast<std::uint32_t>(indices[k]);
        p.position = Eigen::Vector3d(v);
        p.positionAtReaction = Eigen::Vector3d(v + 3);
        p.reaction = Eigen::Vector3d(v + 6);
        p.reactionTorque = Eigen::Vector3d(v + 9);
        p.orientation.coeffs() = Eigen::Vector4d(v + 12);
        p.orientationAtReaction.coeffs() = Eigen::Vector4d(v + 16);
      }
      c.centroid = Eigen::Vector3d(centroid.data());
      c.stateIteration = clock[0];
      c.started = clock[1] != 0;
    }
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    const std::vector<std::uint32_t>& renumbered = problem.Domain().LastElementRenumbering();
    for (Condition& c : conditions_)
      KeepRenumbered(c.elements, renumbered, [](Prescribed& p) -> std::uint32_t& {
        return p.index;
      }); // c0 stays the reference centroid of the set as it was
  }

private:
  // Thesis eq D.8 over the final velocities; the angular part only changes where a rotation is
  // imposed.
  void RefreshKineticEnergy(DEM::DiscreteDomain& domain) const {
    const DEM::ElementArrays& e = domain.Elements();
    const long n = static_cast<long>(e.Size());
    const double *vx = e.velocity.x.data(), *vy = e.velocity.y.data(), *vz = e.velocity.z.data();
    const double* m = e.mass.data();
    double linear = 0.;
#pragma omp parallel for simd schedule(static) reduction(+ : linear) if (n >= 4096)
    for (long i = 0; i < n; ++i)
      linear += DEM::KineticEnergyOf(m[i], vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
    domain.energy.kineticLinear = linear;
    if (!rotates_) return;
    const double *wx = e.angularVelocity.x.data(), *wy = e.angularVelocity.y.data(),
                 *wz = e.angularVelocity.z.data();
    const double* inertia = e.inertia.data();
    double angular = 0.;
#pragma omp parallel for simd schedule(static) reduction(+ : angular) if (n >= 4096)
    for (long i = 0; i < n; ++i)
      angular += DEM::KineticEnergyOf(inertia[i], wx[i] * wx[i] + wy[i] * wy[i] + wz[i] * wz[i]);
    domain.energy.kineticAngular = angular;
  }

  template <class Value>
  static Eigen::Quaterniond Rotation(const DEM::BoundaryConditionInput& input, const Value& value,
                                     std::int64_t iteration) {
    if (input.rotationVector) {
      const auto& r = *input.rotationVector;
      return DEM::RotationMath::FromRotationVector(
          Eigen::Vector3d(value(r[0]), value(r[1]), value(r[2])));
    }
    if (input.quaternion) {
      const auto& q = *input.quaternion; // Qx, Qy, Qz, Qreal
      const Eigen::Quaterniond rotation(value(q[3]), value(q[0]), value(q[1]), value(q[2]));
      const double norm = rotation.norm();
      if (!(norm > 1e-12) || !std::isfinite(norm))
        throw Util::Error("the Quaternion3D of BoundaryCondition '" + input.id + "' is " +
                              (std::isfinite(norm) ? "zero" : "not finite") + " at iteration " +
                              std::to_string(iteration),
                          {}, "its MathFunctions must never vanish together; the identity is "
                              "Qx=\"0\" Qy=\"0\" Qz=\"0\" Qreal=\"1\"");
      return Eigen::Quaterniond(rotation.coeffs() / norm);
    }
    return Eigen::Quaterniond::Identity();
  }

  struct Prescribed {
    std::uint32_t index = 0;
    Eigen::Vector3d position;             // imposed by the last call (x_n)
    Eigen::Quaterniond orientation;       // imposed by the last call (q_n)
    Eigen::Vector3d positionAtReaction;   // where the last reaction was measured (x_{n-1})
    Eigen::Quaterniond orientationAtReaction;
    Eigen::Vector3d reaction = Eigen::Vector3d::Zero();       // R_{n-1}
    Eigen::Vector3d reactionTorque = Eigen::Vector3d::Zero(); // reaction torque at n-1
  };
  struct Condition {
    const DEM::BoundaryConditionInput* input = nullptr;
    bool rotates = false;
    bool turnsOrientations = false;
    bool started = false;
    Eigen::Vector3d imposed = Eigen::Vector3d::Ones(); // 1 on the imposed components, 0 on free ones
    std::int64_t stateIteration = 0; // iteration of the placement in Prescribed::position
    Eigen::Vector3d centroid;         // c0
    std::vector<Prescribed> elements;
  };
  std::vector<Condition> conditions_;
  bool rotates_ = false; // some condition turns the orientations
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyBoundaryCondition, "ApplyBoundaryCondition",
                       ({"ApplyBoundaryCondition3D"}),
                       "Imposes the <BoundaryCondition> displacements and rotations (at time "
                       "t + dt) and adds the reaction work to the external work", ({}))

} // namespace Plugins
