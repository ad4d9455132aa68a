// Check (Check3D): scans the state for consistency and stops the run on the first problem
// (thesis Appendix B.4), after saving the last good state:
//
// * NaN or infinite position, orientation, velocity, angular velocity, force or torque;
// * runaway motion: an element moving more than MaxStepFraction of its radius in one step,
//   |v| dt > f r (or turning more than f rad, |omega| dt > f), elements under a
//   <BoundaryCondition> excepted (their motion is imposed);
// * a kinetic-energy jump: E_k grew by more than EnergyJump between two checks while the
//   previous value, or the energy put in (|external work| + strain energy), was above
//   EnergyFloor (by default the strain energy of all bonds at a uniform 1e-6 strain, so that
//   the first steps of a run from rest, whose kinetic energy grows by large factors from
//   almost nothing, are not mistaken for an instability). Comparing with the energy put in keeps a genuine release (a crack) from being
//   mistaken for an instability: a physical E_k never exceeds what the loads supplied.
//
// Every SnapshotEvery iterations a check that passes keeps an in-memory copy of the domain; on
// failure it is written to OutDir/LastGood_<iteration>.gdd and the error names it.
//
// Place it first in <Processing>: it then sees the placement x_n, the velocity v_{n-1} and the
// forces of step n-1, a consistent state to restart from.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/CriticalTimeStep.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/ParallelSum.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"MaxStepFraction", "double", "0.1", "",
     "largest move in one step, as a fraction of the element radius (> 0)"},
    {"EnergyJump", "double", "1e3", "",
     "largest growth factor of the kinetic energy between two checks (> 1)"},
    {"EnergyFloor", "double", "0", "J",
     "energy below which jumps are not tested (>= 0; 0 = the strain energy of every intact "
     "bond at a strain of 1e-6)"},
    {"SnapshotEvery", "int", "100", "", "iterations between two in-memory good states (>= 1)"},
};

const char* NotFinite(double value) { return std::isnan(value) ? "NaN" : "infinite"; }

class Check final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    maxStepFraction_ = ReadDouble(element, attributeSpecs, "MaxStepFraction");
    energyJump_ = ReadDouble(element, attributeSpecs, "EnergyJump");
    energyFloor_ = ReadDouble(element, attributeSpecs, "EnergyFloor");
    snapshotEvery_ = ReadInt(element, attributeSpecs, "SnapshotEvery");
    Require(maxStepFraction_ > 0., element, "MaxStepFraction",
            "MaxStepFraction must be positive, not " + Text(maxStepFraction_),
            "0.1 stops an element that moves a tenth of its radius in one step");
    Require(energyJump_ > 1., element, "EnergyJump",
            "EnergyJump must be above 1, not " + Text(energyJump_),
            "it is a growth factor of the kinetic energy between two checks, e.g. 1e3");
    Require(energyFloor_ >= 0., element, "EnergyFloor",
            "EnergyFloor cannot be negative, not " + Text(energyFloor_), "it is in J");
    Require(snapshotEvery_ >= 1, element, "SnapshotEvery",
            "SnapshotEvery must be at least 1, not " + std::to_string(snapshotEvery_),
            "the good state is kept every n iterations");
  }

  void Init(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    imposed_.clear();
    MarkPlanes(domain);
    for (const DEM::BoundaryConditionInput& condition : problem.BoundaryConditions())
      for (std::uint32_t i : domain.GetElementSet(condition.setId)) imposed_[i] = 1;
    lastGood_.reset();
    previousKinetic_.reset();
  }

  // The energy-jump test's memory. The last good state is not saved: after a restart it is the
  // checkpoint's own (valid, and saved by the checkpoint itself) until the next snapshot.
  void SaveState(DEM::StateRecord& state) const override {
    if (!previousKinetic_) return;
    state.Put("energy", std::vector<double>{*previousKinetic_, floor_});
    state.PutInteger("previousIteration", previousIteration_);
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    Init(problem);
    lastGood_ = problem.Domain();
    if (state.doubles.count("energy") == 0) return;
    const std::vector<double>& energy = state.Doubles("energy");
    if (energy.size() != 2) throw Util::Error("the saved state of Check is inconsistent");
    previousKinetic_ = energy[0];
    floor_ = energy[1];
    previousIteration_ = state.Integer("previousIteration");
  }

  // Sum over intact bonds of 1/2 k (1e-6 L0)^2, k the bond's translational stiffness.
  static double MicroStrainEnergy(const DEM::DiscreteDomain& domain) {
    const DEM::BondArrays& b = domain.Bonds();
    double energy = 0.;
    for (std::uint32_t i = 0; i < b.Size(); ++i)
      if (!b.broken[i] && b.law[i] != DEM::BondLawTable::Plain)
        energy += 0.5 * b.laws.Get(b.law[i]).StableStiffness(b, i).linear *
                  std::pow(1e-6 * b.restLength[i], 2);
    return energy;
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    MarkPlanes(domain); // in case elements were added since Init
    std::optional<std::string> failure = Scan(domain);
    const double kinetic = domain.energy.Kinetic();
    if (!previousKinetic_) // first check: the bonds have their laws (PreProcessing is over)
      floor_ = energyFloor_ > 0. ? energyFloor_ : MicroStrainEnergy(domain);
    if (!failure && previousKinetic_) failure = EnergyJump(domain, kinetic);
    if (failure) Fail(problem, *failure);
    previousKinetic_ = kinetic;
    previousIteration_ = domain.iteration;
    if (!lastGood_ || domain.iteration - lastGood_->iteration >= snapshotEvery_)
      lastGood_ = domain; // O(size) copy, once every SnapshotEvery iterations
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    const std::vector<std::uint32_t>& renumbered = problem.Domain().LastElementRenumbering();
    imposed_.resize(renumbered.size(), 0); // elements added since the last call included
    KeepIf(imposed_, renumbered); // the last good state stays that of before the removal
  }

private:
  // Elements added since the last call join imposed_; a plane's motion is imposed (and its
  // radius 0: no step fraction).
  void MarkPlanes(const DEM::DiscreteDomain& domain) {
    const std::size_t known = imposed_.size();
    imposed_.resize(domain.ElementCount(), 0);
    for (std::size_t i = known; i < imposed_.size(); ++i)
      imposed_[i] = domain.Elements().IsPlane(static_cast<std::uint32_t>(i)) ? 1 : 0;
  }

  // A fast pass (branch-free, vectorisable) tells whether anything is wrong; only then the
  // detailed pass finds the first culprit and words the message.
  std::optional<std::string> Scan(const DEM::DiscreteDomain& domain) const {
    const DEM::ElementArrays& e = domain.Elements();
    const double dt2 = domain.timeStep > 0. ? domain.timeStep * domain.timeStep : 0.;
    const double f2 = maxStepFraction_ * maxStepFraction_;
    const long n = static_cast<long>(e.Size());
    const double* const arrays[] = {
        e.position.x.data(),        e.position.y.data(),        e.position.z.data(),
        e.velocity.x.data(),        e.velocity.y.data(),        e.velocity.z.data(),
        e.angularVelocity.x.data(), e.angularVelocity.y.data(), e.angularVelocity.z.data(),
        e.force.x.data(),           e.force.y.data(),           e.force.z.data(),
        e.torque.x.data(),          e.torque.y.data(),          e.torque.z.data(),
        e.orientation.w.data(),     e.orientation.x.data(),     e.orientation.y.data(),
        e.orientation.z.data()};
    const double *vx = arrays[3], *vy = arrays[4], *vz = arrays[5];
    const double *wx = arrays[6], *wy = arrays[7], *wz = arrays[8];
    const double* r = e.radius.data();
    const std::uint8_t* imposed = imposed_.data();
    const double bad = DEM::ParallelSum(n, [&](long i) {
      int notFinite = 0;
      for (const double* a : arrays) notFinite |= !std::isfinite(a[i]);
      const double v2 = vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
      const double w2 = wx[i] * wx[i] + wy[i] * wy[i] + wz[i] * wz[i];
      const int runaway = (imposed[i] == 0) & ((v2 * dt2 > f2 * r[i] * r[i]) | (w2 * dt2 > f2));
      return static_cast<double>(notFinite | runaway);
    });
    return bad > 0. ? FirstFailure(domain) : std::nullopt;
  }

  std::optional<std::string> FirstFailure(const DEM::DiscreteDomain& domain) const {
    const DEM::ElementArrays& e = domain.Elements();
    const double dt = domain.timeStep;
    const double f2 = maxStepFraction_ * maxStepFraction_;
    const struct {
      const char* name;
      const DEM::Vec3Array* array;
    } vectors[] = {{"position", &e.position},
                   {"velocity", &e.velocity},
                   {"angular velocity", &e.angularVelocity},
                   {"force", &e.force},
                   {"torque", &e.torque}};
    for (std::size_t i = 0; i < e.Size(); ++i) {
      for (const auto& [name, array] : vectors)
        for (double c : {array->x[i], array->y[i], array->z[i]})
          if (!std::isfinite(c))
            return Element(i) + name + " is " + NotFinite(c) + At(domain);
      for (double c : {e.orientation.w[i], e.orientation.x[i], e.orientation.y[i],
                       e.orientation.z[i]})
        if (!std::isfinite(c))
          return Element(i) + "orientation is " + NotFinite(c) + At(domain);
      if (imposed_[i] || !(dt > 0.)) continue;
      const double r = e.radius[i];
      const double step = e.velocity.Get(i).norm() * dt;
      if (step * step > f2 * r * r)
        return Element(i) + "moved " + Text(step / r) + " of its radius in one step (|v| dt = " +
               Text(step) + " m, r = " + Text(r) + " m, limit MaxStepFraction = " +
               Text(maxStepFraction_) + ")" + At(domain);
      const double turn = e.angularVelocity.Get(i).norm() * dt;
      if (turn * turn > f2)
        return Element(i) + "turned " + Text(turn) + " rad in one step (limit MaxStepFraction = " +
               Text(maxStepFraction_) + " rad)" + At(domain);
    }
    return std::nullopt;
  }

  std::optional<std::string> EnergyJump(const DEM::DiscreteDomain& domain, double kinetic) const {
    const double supplied = std::abs(domain.energy.externalWork) + domain.energy.Strain();
    const double reference = std::max(*previousKinetic_, supplied);
    if (!(reference > floor_) || !(kinetic > energyJump_ * reference)) return std::nullopt;
    return "kinetic energy jumped from " + Text(*previousKinetic_) + " J to " + Text(kinetic) +
           " J (x " + Text(kinetic / reference) + " of max(previous, energy supplied = " +
           Text(supplied) + " J), limit EnergyJump = " + Text(energyJump_) +
           ") between iterations " + std::to_string(previousIteration_) + " and " +
           std::to_string(domain.iteration) + At(domain, false);
  }

  static std::string Element(std::size_t i) { return "element " + std::to_string(i) + ": "; }
  static std::string At(const DEM::DiscreteDomain& domain, bool withIteration = true) {
    return (withIteration ? " at iteration " + std::to_string(domain.iteration) : std::string()) +
           " (t = " + Text(domain.time) + " s)";
  }

  [[noreturn]] void Fail(DEM::ComputeProblem& problem, const std::string& message) {
    DEM::DiscreteDomain& domain = problem.Domain();
    // Every failure is numerical (NaN/inf, runaway, energy creation): the time step is the first
    // suspect unless it is well below the stability limit 2/omega_max (docs/decisions.md),
    // estimated on the last good state (the failed one may hold NaN).
    const DEM::DiscreteDomain& reference = lastGood_ ? *lastGood_ : domain;
    const double dt = domain.timeStep;
    const double tOs = DEM::CriticalTimeStep::Compute(domain);
    const double limit = DEM::CriticalTimeStep::EstimateStabilityLimit(reference).criticalStep;
    std::string measure;
    if (std::isfinite(tOs) && tOs > 0.)
      measure += " = " + Text(dt / tOs) + " x min sqrt(M/K) = " + Text(tOs) + " s";
    const bool limitKnown = std::isfinite(limit) && limit > 0.;
    if (limitKnown)
      measure += (measure.empty() ? " = " : " and ") + Text(dt / limit) +
                 " x the stability limit 2/omega_max = " + Text(limit) + " s";
    std::string hint;
    if (limitKnown && dt < 0.8 * limit)
      hint = "the time step dt = " + Text(dt) + " s" + measure +
             " is below the stability limit: look for a non-physical input (huge load or "
             "displacement, tiny mass, overlapping elements, a free element under a load) or a "
             "plugin writing NaN";
    else
      hint = "the time step is probably above the critical step: lower ComputeOptimalTimeStep "
             "Ratio, currently dt = " + Text(dt) + " s" + measure;
    if (lastGood_) {
      const std::string path = IterationFile(problem, "LastGood", lastGood_->iteration);
      try {
        DEM::DomainFile::Save(*lastGood_, path);
        hint += "; the last good state (iteration " + std::to_string(lastGood_->iteration) +
                ") is saved in " + path;
      } catch (const std::exception& error) {
        hint += std::string("; the last good state could not be saved: ") + error.what();
      }
    } else {
      hint += "; no good state was seen, nothing saved";
    }
    throw Util::Error(message, {}, hint);
  }

  double maxStepFraction_ = 0.1, energyJump_ = 1e3, energyFloor_ = 0., floor_ = 0.;
  int snapshotEvery_ = 100;
  std::vector<std::uint8_t> imposed_;
  std::optional<DEM::DiscreteDomain> lastGood_;
  std::optional<double> previousKinetic_;
  std::int64_t previousIteration_ = 0;
};

} // namespace

GRANOO_REGISTER_PLUGIN(Check, "Check", ({"Check3D"}),
                       "Stops the run on NaN/inf, runaway motion or a kinetic-energy jump, "
                       "saving the last good state", (attributeSpecs))

} // namespace Plugins
