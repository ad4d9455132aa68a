// ApplyTopWall: the top wall of the lapping block (thesis §4.3.4, Fig 4.12): the elements of a
// set (the block's top layer) move together as one rigid body along one axis, pushed by the
// preload F_pr (eq 4.16, or a given force) spread evenly, f_pr = F_pr / N on each (eq 4.14),
// and by the forces the rest of the domain exerts on them. Their other components and their
// orientations keep their reference values. Run after the integrators (it replaces their
// motion for the wall) and before ApplyBoundaryCondition.
//   Unidirectional (the thesis's): the wall may only move in the preload's direction (down),
//                  so the block follows the material it loses but never springs back;
//   ConstantForce: the wall moves both ways under the constant preload.
// The wall's degree of freedom s (its displacement along the axis) is integrated by velocity
// Verlet with mass M = sum of the wall's masses and force F = sum of the elements' forces
// along the axis + F_pr; a unidirectional wall whose step would go back stops (s kept,
// velocity zero). With Rigid="no" each element is such a wall alone, of its own mass, force
// and share F_pr / N (GAP-19 leaves the choice open). The preload's work is added to the
// external work.
//   Eq 4.16: F_pr = M_pr g L_X L_Z / (pi R_s^2), the lapped sample's weight-like preload
// M_pr g over its face of radius R_s, on the block's section L_X L_Z (the periodic cell's
// periods along the two other axes when PreloadMass is given).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <cmath>

namespace Plugins {
namespace {

constexpr double Gravity = 9.81; // m/s^2, the thesis's g

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Set", "string", std::nullopt, "", "Id of the element set of the wall (the top layer)"},
    {"Mode", "string", "Unidirectional", "", "Unidirectional (only along the preload) or ConstantForce"},
    {"Axis", "string", "Y", "", "the axis the wall moves along"},
    {"Preload", "double", "0", "N", "F_pr, the total preload, along -Axis (> 0 pushes down)"},
    {"PreloadMass", "double", "0", "kg",
     "M_pr of eq 4.16 (instead of Preload): F_pr = M_pr g L_X L_Z / (pi R_s^2)"},
    {"SampleRadius", "double", "0", "m", "R_s of eq 4.16, the lapped sample's radius"},
    {"Rigid", "bool", "yes", "",
     "yes: the set moves as one body; no: each element along the axis alone, F_pr / N each"},
};

class ApplyTopWall final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    setId_ = ReadString(element, attributeSpecs, "Set");
    const std::string mode = ReadString(element, attributeSpecs, "Mode");
    Require(mode == "Unidirectional" || mode == "ConstantForce", element, "Mode",
            "unknown mode '" + mode + "'", "Unidirectional or ConstantForce");
    unidirectional_ = mode == "Unidirectional";
    axis_ = ReadAxis(element, attributeSpecs, "Axis");
    preload_ = ReadDouble(element, attributeSpecs, "Preload");
    mass_ = ReadDouble(element, attributeSpecs, "PreloadMass");
    sampleRadius_ = ReadDouble(element, attributeSpecs, "SampleRadius");
    rigid_ = ReadBool(element, attributeSpecs, "Rigid");
    Require(std::isfinite(preload_), element, "Preload", "the preload is not finite", "in N");
    Require(mass_ >= 0. && std::isfinite(mass_), element, "PreloadMass",
            "the preload mass must be 0 or positive", "the thesis's reference is 1.6 kg");
    Require((mass_ > 0.) == (sampleRadius_ > 0.) && sampleRadius_ >= 0., element,
            "SampleRadius", "PreloadMass and SampleRadius go together (eq 4.16)",
            "give both, or a Preload in N");
    Require(!(mass_ > 0. && preload_ != 0.), element, "Preload",
            "give either Preload or PreloadMass", "eq 4.16 turns PreloadMass into a Preload");
    where_ = element.Where("Set");
  }

  void Init(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    const DEM::ElementArrays& e = domain.Elements();
    const std::vector<std::uint32_t> wall = ElementIndices(domain, setId_);
    if (wall.empty())
      throw Util::Error("the wall set '" + setId_ + "' is empty", where_, "give the top layer");
    if (mass_ > 0.) {
      const DEM::PeriodicBox& box = domain.Periodicity();
      const int a = (axis_ + 1) % 3, b = (axis_ + 2) % 3;
      if (!box.periodic[a] || !box.periodic[b])
        throw Util::Error("eq 4.16 needs the block's section: the domain must be periodic "
                          "along the two axes across the wall's",
                          where_, "give a Preload in N instead");
      preload_ = mass_ * Gravity * box.length[a] * box.length[b] /
                 (M_PI * sampleRadius_ * sampleRadius_); // eq 4.16
    }
    wall_.clear();
    for (const std::uint32_t i : wall) wall_.push_back({i, e.position.Get(i), Dof{}});
    wallMass_ = WallMass(domain);
    wallDof_ = Dof{};
    problem.SetResult("top_wall_preload", preload_);
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    DEM::ElementArrays& e = domain.Elements();
    const double dt = domain.timeStep;
    const Eigen::Vector3d unit = Eigen::Vector3d::Unit(axis_);
    const auto place = [&](const Member& m, const Dof& dof) {
      const std::uint32_t i = m.index;
      e.position.Set(i, m.start + dof.offset * unit);
      e.velocity.Set(i, dof.velocity * unit);
      e.acceleration.Set(i, Eigen::Vector3d::Zero());
      e.angularVelocity.Set(i, Eigen::Vector3d::Zero());
      e.angularAcceleration.Set(i, Eigen::Vector3d::Zero());
      e.orientation.Set(i, e.initialOrientation.Get(i));
    };
    double mean = 0.;
    if (rigid_) {
      double force = -preload_; // each element's share f_pr = F_pr / N (eq 4.14), summed
      for (const Member& m : wall_) force += e.force.Get(m.index)[axis_];
      domain.energy.externalWork += -preload_ * Advance(wallDof_, force, wallMass_, dt);
      for (const Member& m : wall_) place(m, wallDof_);
      mean = wallDof_.offset;
    } else {
      const double share = preload_ / static_cast<double>(wall_.size()); // eq 4.14
      for (Member& m : wall_) {
        const double force = e.force.Get(m.index)[axis_] - share;
        domain.energy.externalWork += -share * Advance(m.dof, force, e.mass[m.index], dt);
        place(m, m.dof);
        mean += m.dof.offset / static_cast<double>(wall_.size());
      }
    }
    SumKineticEnergy(domain);
    problem.SetResult("top_wall_displacement", mean);
  }

  // The wall's members with their start positions, and the degrees of freedom (the rigid
  // wall's, or each member's) with their Verlet state.
  void SaveState(DEM::StateRecord& state) const override {
    std::vector<std::int64_t> indices;
    std::vector<double> values;
    for (const Member& m : wall_) {
      indices.push_back(m.index);
      values.insert(values.end(), m.start.data(), m.start.data() + 3);
      Append(values, m.dof);
    }
    Append(values, wallDof_);
    state.Put("members", std::move(indices));
    state.Put("state", std::move(values));
  }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    Init(problem);
    const std::vector<std::int64_t>& indices = state.Integers("members");
    const std::vector<double>& values = state.Doubles("state");
    if (values.size() != 7 * indices.size() + 4)
      throw Util::Error("the saved state of the top wall is inconsistent");
    wall_.clear();
    const double* v = values.data();
    for (const std::int64_t i : indices) {
      wall_.push_back({static_cast<std::uint32_t>(i), Eigen::Vector3d(v), Read(v + 3)});
      v += 7;
    }
    wallDof_ = Read(v);
    wallMass_ = WallMass(problem.Domain());
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    KeepRenumbered(wall_, problem.Domain().LastElementRenumbering(),
                   [](Member& m) -> std::uint32_t& { return m.index; });
    if (wall_.empty()) throw CannotFollowRemoval("ApplyTopWall", "its whole wall was removed");
    wallMass_ = WallMass(problem.Domain());
  }

private:
  // One degree of freedom along the axis: the displacement s from the start.
  struct Dof {
    double offset = 0., velocity = 0., acceleration = 0.;
    bool started = false;
  };
  struct Member {
    std::uint32_t index;
    Eigen::Vector3d start; // its position at Init
    Dof dof;               // its own (Rigid="no")
  };
  // Velocity Verlet (thesis eqs 2.1-2.3), F_n at the current placement s_n:
  // v_n = v_{n-1} + dt (a_{n-1} + a_n) / 2 (no kick on the first step), then
  // s_{n+1} = s_n + dt v_n + dt^2 a_n / 2; unidirectional: a step back is cancelled and the
  // velocity zeroed. Returns the step.
  double Advance(Dof& s, double force, double mass, double dt) const {
    const double a = force / mass;
    if (s.started) s.velocity += 0.5 * dt * (s.acceleration + a);
    s.started = true;
    s.acceleration = a;
    if (unidirectional_ && s.velocity * preload_ > 0.) s.velocity = 0.; // never back up
    double step = dt * s.velocity + 0.5 * dt * dt * a;
    if (unidirectional_ && step * preload_ > 0.) step = 0.;
    s.offset += step;
    return step;
  }
  static void Append(std::vector<double>& values, const Dof& s) {
    values.insert(values.end(), {s.offset, s.velocity, s.acceleration, s.started ? 1. : 0.});
  }
  static Dof Read(const double* v) { return {v[0], v[1], v[2], v[3] != 0.}; }
  double WallMass(const DEM::DiscreteDomain& domain) const {
    double mass = 0.;
    for (const Member& m : wall_) mass += domain.Elements().mass[m.index];
    return mass;
  }

  std::string setId_;
  bool unidirectional_ = true;
  int axis_ = 1;
  double preload_ = 0., mass_ = 0., sampleRadius_ = 0.;
  Util::SourceLocation where_;
  std::vector<Member> wall_;
  bool rigid_ = true;
  double wallMass_ = 0.;
  Dof wallDof_; // the rigid wall's
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyTopWall, "ApplyTopWall", ({}),
                       "The lapping block's top wall: a set moving as one rigid body along an "
                       "axis under a preload (eqs 4.14, 4.16), only downward or both ways",
                       (attributeSpecs))

} // namespace Plugins
