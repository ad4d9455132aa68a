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
// velocity zero). The preload's work is added to the external work.
//   Eq 4.16: F_pr = M_pr g L_X L_Z / (pi R_s^2), the lapped sample's weight-like preload
// M_pr g over its face of radius R_s, on the block's section L_X L_Z (the periodic cell's
// periods along the two other axes when PreloadMass is given).

#include "PlugInSupport.hpp"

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
    for (const std::uint32_t i : wall) wall_.push_back({i, e.position.Get(i)});
    wallMass_ = WallMass(domain);
    offset_ = velocity_ = acceleration_ = 0.;
    started_ = false;
    problem.SetResult("top_wall_preload", preload_);
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    DEM::ElementArrays& e = domain.Elements();
    const double dt = domain.timeStep;
    double force = -preload_; // each element's share f_pr = F_pr / N (eq 4.14), summed
    for (const Member& m : wall_) force += e.force.Get(m.index)[axis_];
    // Velocity Verlet (thesis eqs 2.1-2.3), F_n at the wall's current placement s_n:
    // v_n = v_{n-1} + dt (a_{n-1} + a_n) / 2 (no kick on the first step), then
    // s_{n+1} = s_n + dt v_n + dt^2 a_n / 2.
    const double a = force / wallMass_;
    if (started_) velocity_ += 0.5 * dt * (acceleration_ + a);
    started_ = true;
    acceleration_ = a;
    if (unidirectional_ && velocity_ * preload_ > 0.) velocity_ = 0.; // never back up
    double step = dt * velocity_ + 0.5 * dt * dt * a;
    if (unidirectional_ && step * preload_ > 0.) step = 0.;
    offset_ += step;
    domain.energy.externalWork += -preload_ * step;
    const Eigen::Vector3d unit = Eigen::Vector3d::Unit(axis_);
    for (const Member& m : wall_) {
      const std::uint32_t i = m.index;
      e.position.Set(i, m.start + offset_ * unit);
      e.velocity.Set(i, velocity_ * unit);
      e.acceleration.Set(i, Eigen::Vector3d::Zero());
      e.angularVelocity.Set(i, Eigen::Vector3d::Zero());
      e.angularAcceleration.Set(i, Eigen::Vector3d::Zero());
      e.orientation.Set(i, e.initialOrientation.Get(i));
    }
    SumKineticEnergy(domain);
    problem.SetResult("top_wall_displacement", offset_);
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    KeepRenumbered(wall_, problem.Domain().LastElementRenumbering(),
                   [](Member& m) -> std::uint32_t& { return m.index; });
    if (wall_.empty()) throw CannotFollowRemoval("ApplyTopWall", "its whole wall was removed");
    wallMass_ = WallMass(problem.Domain());
  }

private:
  struct Member {
    std::uint32_t index;
    Eigen::Vector3d start; // its position at Init
  };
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
  double wallMass_ = 0., offset_ = 0., velocity_ = 0., acceleration_ = 0.;
  bool started_ = false;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyTopWall, "ApplyTopWall", ({}),
                       "The lapping block's top wall: a set moving as one rigid body along an "
                       "axis under a preload (eqs 4.14, 4.16), only downward or both ways",
                       (attributeSpecs))

} // namespace Plugins
