// SolveStatic (PreProcessing or Processing): the static equilibrium of the bonded sample under
// the input's <Load>s and <BoundaryCondition>s, by Newton iterations on the exact beam law
// (DEM::StaticSolver) instead of dynamic relaxation (docs/decisions.md, "Static solver").
//
// Loads and conditions are evaluated at iteration `Iteration` (default: TotIteration, the
// iteration at which PostProcessing evaluates them, so ComputeElasticProperties sees the same
// force) and time Iteration * dt:
//  * a <Load> puts F/n on each of the n elements of its set, as ApplyLoad does (eq 3.10);
//  * a <BoundaryCondition> imposes x = c0 + R (x0 - c0) + d and, when it has a rotation,
//    q = R q0, as ApplyBoundaryCondition does (thesis Appendices B.7, F-G).
//
// Mode="Equilibrium" solves once. Mode="Failure" is the displacement-controlled rupture test
// (thesis §3.6.2-3.6.4) by DEM::StaticFailure: the conditions' displacement d and rotation vector
// are scaled by a load factor lambda (1 = their value at Iteration) which grows until the measured
// reaction (component Measure of the reaction on the set of condition MeasureId) has dropped by
// Drop after its peak; the beams past their threshold break at each increment. The curve goes to
// OutDir/static_failure.csv, the peak to results.json (static_peak_measure, static_peak_factor,
// static_broken_at_peak, static_broken_final).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/DEM/RotationMath.hpp"
#include "GranOO/DEM/StaticFailure.hpp"
#include "GranOO/DEM/StaticSolver.hpp"
#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Json.hpp"
#include "GranOO/Util/Logger.hpp"

#include <cmath>
#include <memory>
#include <sstream>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Mode", "string", "Equilibrium", "",
     "Equilibrium (one solve) or Failure (displacement-controlled loading to rupture)"},
    {"Iteration", "int", "-1", "",
     "iteration at which the Load/BoundaryCondition functions are evaluated (-1 = TotIteration)"},
    {"Tolerance", "double", "0", "",
     "Newton tolerance on max |net force| / typical bond force (torques over force x radius); "
     "0 = 1e-7 for Equilibrium, 1e-5 for Failure"},
    {"MaxIterations", "int", "40", "", "Newton iterations per solve (>= 1)"},
    {"MeasureId", "string", "", "",
     "Failure: Id of the <BoundaryCondition> whose reaction is measured (default: the last)"},
    {"Measure", "string", "ForceX", "",
     "Failure: ForceX|ForceY|ForceZ|MomentX|MomentY|MomentZ of that reaction (moment about "
     "the set's reference centroid)"},
    {"MaxIncrement", "double", "0.05", "", "Failure: largest load-factor step (> 0)"},
    {"Drop", "double", "0.5", "", "Failure: stop when the load fell by this fraction of its peak"},
    {"MaxFactor", "double", "100", "", "Failure: give up beyond this load factor"},
};

const char* const measureNames[] = {"ForceX", "ForceY", "ForceZ", "MomentX", "MomentY", "MomentZ"};

class SolveStatic final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    const std::string mode = ReadString(element, attributeSpecs, "Mode");
    Require(mode == "Equilibrium" || mode == "Failure", element, "Mode",
            "unknown mode '" + mode + "'", "Mode is Equilibrium or Failure");
    failure_ = mode == "Failure";
    iteration_ = ReadInt(element, attributeSpecs, "Iteration");
    const double tolerance = ReadDouble(element, attributeSpecs, "Tolerance");
    if (tolerance != 0.) options_.solver.tolerance = tolerance;
    else if (!failure_) options_.solver.tolerance = DEM::StaticSolver::Options{}.tolerance;
    options_.solver.maxIterations = ReadInt(element, attributeSpecs, "MaxIterations");
    measureId_ = ReadString(element, attributeSpecs, "MeasureId");
    const std::string measure = ReadString(element, attributeSpecs, "Measure");
    measure_ = -1;
    for (int k = 0; k < 6; ++k)
      if (measure == measureNames[k]) measure_ = k;
    Require(measure_ >= 0, element, "Measure", "unknown measure '" + measure + "'",
            "Measure is ForceX, ForceY, ForceZ, MomentX, MomentY or MomentZ");
    options_.maxIncrement = ReadDouble(element, attributeSpecs, "MaxIncrement");
    options_.drop = ReadDouble(element, attributeSpecs, "Drop");
    options_.maxFactor = ReadDouble(element, attributeSpecs, "MaxFactor");
    Require(tolerance >= 0., element, "Tolerance", "must be positive (or 0: the default)",
            "the round-off floor is about 1e-8 on a compacted sample");
    Require(options_.solver.maxIterations >= 1, element, "MaxIterations", "must be >= 1",
            "an elastic test converges in 2-4 iterations");
    Require(options_.maxIncrement > 0., element, "MaxIncrement", "must be positive",
            "0.05 of the displacement written in the BoundaryCondition");
    Require(options_.drop > 0. && options_.drop < 1., element, "Drop", "must lie in (0, 1)",
            "0.5 stops once the load has fallen to half its peak");
    Require(options_.maxFactor > 0., element, "MaxFactor", "must be positive",
            "the load factor multiplies the BoundaryCondition displacements");
  }

  void Init(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    loads_.clear();
    for (const DEM::LoadInput& input : problem.Loads()) {
      loads_.push_back({&input, ElementIndices(domain, input.setId)});
      if (loads_.back().elements.empty())
        throw Util::Error("the element set '" + input.setId + "' of Load '" + input.id +
                              "' is empty",
                          {}, "a total force needs at least one element to act on");
    }
    conditions_.clear();
    for (const DEM::BoundaryConditionInput& input : problem.BoundaryConditions()) {
      Condition c{&input, ElementIndices(domain, input.setId), Eigen::Vector3d::Zero()};
      for (std::uint32_t i : c.elements) c.centroid += domain.Elements().initialPosition.Get(i);
      c.centroid /= static_cast<double>(std::max<std::size_t>(1, c.elements.size()));
      conditions_.push_back(std::move(c));
    }
    measured_ = nullptr;
    if (failure_) {
      for (const Condition& c : conditions_)
        if (measureId_.empty() || c.input->id == measureId_) measured_ = &c;
      if (!measured_)
        throw Util::Error("SolveStatic: Mode=\"Failure\" needs a <BoundaryCondition>" +
                              (measureId_.empty() ? std::string() : " '" + measureId_ + "'"),
                          {},
                          "the rupture test is driven by imposed displacements (thesis §3.6.2)");
    }
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    const long iteration = iteration_ >= 0 ? iteration_ : static_cast<long>(problem.TotalIterations());
    const double time = static_cast<double>(iteration) * domain.timeStep;
    const auto value = [&](const DEM::ScalarInput& s) {
      return s.function ? s.function->ValueAt(iteration, time) : s.constant;
    };
    for (Condition& c : conditions_) {
      const auto& in = *c.input;
      c.displacement = {value(in.displacement[0]), value(in.displacement[1]),
                        value(in.displacement[2])};
      c.rotates = in.quaternion.has_value() || in.rotationVector.has_value();
      c.rotation = Eigen::Vector3d::Zero();
      if (in.rotationVector)
        c.rotation = {value((*in.rotationVector)[0]), value((*in.rotationVector)[1]),
                      value((*in.rotationVector)[2])};
      else if (in.quaternion)
        c.rotation = RotationVector(Eigen::Quaterniond(value((*in.quaternion)[3]),
                                                       value((*in.quaternion)[0]),
                                                       value((*in.quaternion)[1]),
                                                       value((*in.quaternion)[2]))
                                        .normalized());
    }
    DEM::StaticSolver solver(domain);
    for (const Load& load : loads_) {
      const Eigen::Vector3d total(value(load.input->totalForce[0]), value(load.input->totalForce[1]),
                                  value(load.input->totalForce[2]));
      const Eigen::Vector3d share = total / static_cast<double>(load.elements.size()); // eq 3.10
      for (std::uint32_t i : load.elements) solver.SetForce(i, share);
    }
    if (!failure_) {
      Prescribe(solver, domain, 1.);
      const DEM::StaticSolver::Result r = solver.Solve(options_.solver);
      Report(problem, r);
      return;
    }
    const DEM::StaticFailure::Result r = DEM::StaticFailure::Run(
        solver, domain, [&](double factor) { Prescribe(solver, domain, factor); },
        [&]() { return Measure(solver); }, options_);
    WriteCurve(problem, r);
  }

  void ElementsRemoved(DEM::ComputeProblem&) override {
    throw CannotFollowRemoval("SolveStatic", "its supports keep their elements");
  }

private:
  struct Load {
    const DEM::LoadInput* input;
    std::vector<std::uint32_t> elements;
  };
  struct Condition {
    const DEM::BoundaryConditionInput* input;
    std::vector<std::uint32_t> elements;
    Eigen::Vector3d centroid; // c0
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero(); // rotation vector of R
    bool rotates = false;
  };

  // The placements of ApplyBoundaryCondition with d and the rotation scaled by factor.
  void Prescribe(DEM::StaticSolver& solver, const DEM::DiscreteDomain& domain,
                 double factor) const {
    const DEM::ElementArrays& e = domain.Elements();
    for (const Condition& c : conditions_) {
      const Eigen::Quaterniond rotation =
          DEM::RotationMath::FromRotationVector(factor * c.rotation);
      for (std::uint32_t i : c.elements) {
        const Eigen::Vector3d x0 = e.initialPosition.Get(i);
        const Eigen::Vector3d x = c.centroid + rotation * (x0 - c.centroid) + factor * c.displacement;
        if (c.rotates && c.input->prescribedAxes == DEM::StaticSolver::AllAxes)
          solver.Prescribe(i, x, rotation * e.initialOrientation.Get(i));
        else
          solver.Prescribe(i, x, c.input->prescribedAxes);
      }
    }
  }

  // The support's reaction on the measured set: minus the bond reactions on it.
  double Measure(const DEM::StaticSolver& solver) const {
    if (measure_ < 3) return -solver.BondForceOn(measured_->elements)[measure_];
    return -solver.BondMomentOn(measured_->elements, measured_->centroid)[measure_ - 3];
  }

  void Report(DEM::ComputeProblem& problem, const DEM::StaticSolver::Result& r) const {
    problem.SetResult("static_iterations", r.iterations);
    problem.SetResult("static_residual", r.residual);
    if (!r.converged)
      throw Util::Error("SolveStatic: no equilibrium after " + std::to_string(r.iterations) +
                            " Newton iterations (residual " + Text(r.residual) + ")",
                        {}, "raise MaxIterations, or Tolerance; a large load may be past the "
                            "range of the small-rotation beam law");
    if (r.unsupportedLoaded > 0)
      Util::Log(Util::Logger::Level::Warning)
          << "SolveStatic: " << r.unsupportedLoaded
          << " loaded element(s) are not bonded to any supported element: their load is not "
             "transmitted (unbonded elements of the sample?)";
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info) << "SolveStatic: equilibrium in " << r.iterations
                                           << " Newton iterations (residual " << Text(r.residual)
                                           << ")";
  }

  void WriteCurve(DEM::ComputeProblem& problem, const DEM::StaticFailure::Result& r) const {
    std::ostringstream csv;
    csv << "factor,measure,broken\n";
    for (const DEM::StaticFailure::Point& p : r.curve)
      csv << Util::Json::Number(p.factor) << ',' << Util::Json::Number(p.measure) << ','
          << p.broken << '\n';
    Util::WriteFileAtomically(problem.OutputPath("static_failure.csv"), csv.str());
    const DEM::StaticFailure::Point peak = r.curve.empty() ? DEM::StaticFailure::Point{} : r.curve[r.peak];
    problem.SetResult("static_peak_measure", peak.measure);
    problem.SetResult("static_peak_factor", peak.factor);
    problem.SetResult("static_broken_at_peak", static_cast<double>(peak.broken));
    problem.SetResult("static_broken_final",
                      static_cast<double>(r.curve.empty() ? 0 : r.curve.back().broken));
    problem.SetResult("static_failed", r.failed ? "yes" : "no");
    problem.SetResult("static_unstable", r.unstable ? "yes" : "no");
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info)
          << "SolveStatic: peak " << measureNames[measure_] << " " << Text(peak.measure)
          << " at load factor " << Text(peak.factor) << " (" << r.curve.size()
          << " solutions, " << (r.curve.empty() ? 0 : r.curve.back().broken) << " broken bonds)";
  }

  bool failure_ = false;
  int iteration_ = -1;
  std::string measureId_;
  int measure_ = 0;
  DEM::StaticFailure::Options options_;
  std::vector<Load> loads_;
  std::vector<Condition> conditions_;
  const Condition* measured_ = nullptr;
};

} // namespace

GRANOO_REGISTER_PLUGIN(SolveStatic, "SolveStatic", ({"SolveStatic3D"}),
                       "Static equilibrium under the Loads and BoundaryConditions by Newton "
                       "iterations on the exact beam law, or displacement-controlled loading to "
                       "rupture (Mode=Failure)",
                       (attributeSpecs))

} // namespace Plugins
