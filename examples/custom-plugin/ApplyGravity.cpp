// ApplyGravity: a user plugin. At every run it adds its weight m g to each element of a set:
//
//   f_i += m_i g d          (g = Acceleration in m/s^2, d = the unit vector of Direction)
//
// Its work is added to the external work of the energy account (thesis eq D.3), which the Energy
// sensor and the Check plugin read: the weight is constant, so the work between two runs is
// exactly g d . sum_i m_i (x_i,n - x_i,n-1).
//
// Place it in <Processing> after ResetLoad (which zeroes the forces) and before the integrators,
// like ApplyLoad:
//
//   <PlugIn Id="ApplyGravity" Acceleration="9.81" Direction="-Z" Set="Global"/>
//
// The plugin is written against the installed headers only (GranOO/DEM/..., GranOO/Plugins/...),
// as any user plugin.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/Util/XmlElement.hpp"

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace {

// The attribute declarations: name, type ("double", "int", "long", "bool" or "string"), default
// as written in an input (std::nullopt: required), SI unit, one-line description. GranOO checks
// every <PlugIn Id="ApplyGravity" .../> against them before ReadXml is called (an unknown or
// misspelt attribute is an error with its line), and `my-granoo`'s inputs document them.
const std::vector<Util::AttributeSpec> attributes = {
    {"Acceleration", "double", "9.81", "m/s^2", "gravitational acceleration g (>= 0)"},
    {"Direction", "string", "-Z", "", "direction of the weight: X, Y, Z, -X, -Y or -Z"},
    {"Set", "string", "Global", "", "Id of the element set that has weight"},
};

class ApplyGravity final : public DEM::PlugIn {
public:
  // Reads and checks the attributes with the helpers of GranOO/Plugins/PlugInSupport.hpp:
  // ReadDouble/ReadString give the value written in the input, else the declared default (so
  // each default is written once, above), and Require reports a non-physical value with the
  // file, line and attribute.
  void ReadXml(const Util::XmlElement& element) override {
    acceleration_ = Plugins::ReadDouble(element, attributes, "Acceleration");
    Plugins::Require(acceleration_ >= 0. && std::isfinite(acceleration_), element, "Acceleration",
                     "the acceleration must be a finite number >= 0, not " +
                         Plugins::Text(acceleration_),
                     "Acceleration is in m/s^2 (9.81 on Earth); Direction gives the sign");
    const std::string direction = Plugins::ReadString(element, attributes, "Direction");
    const bool negative = !direction.empty() && direction[0] == '-';
    const std::string axis = negative ? direction.substr(1) : direction;
    const int index = axis == "X" ? 0 : axis == "Y" ? 1 : axis == "Z" ? 2 : -1;
    Plugins::Require(index >= 0, element, "Direction", "unknown direction '" + direction + "'",
                     "write X, Y, Z, -X, -Y or -Z");
    direction_ = Eigen::Vector3d::Zero();
    direction_[index] = negative ? -1. : 1.;
    setId_ = Plugins::ReadString(element, attributes, "Set");
  }

  // Called once the sample is loaded: look the set up now, so that a wrong Id fails before the
  // first iteration (GetElementSet throws a Util::Error listing the known sets).
  void Init(DEM::ComputeProblem& problem) override {
    elements_ = problem.Domain().GetElementSet(setId_).Items();
    started_ = false;
  }

  // Called at every iteration (or every IterLoop iterations) of <Processing>.
  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    DEM::ElementArrays& e = domain.Elements();
    const Eigen::Vector3d g = acceleration_ * direction_;
    Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero(); // sum_i m_i x_i
    for (std::uint32_t i : elements_) {
      e.force.Add(i, e.mass[i] * g);
      firstMoment += e.mass[i] * e.position.Get(i);
    }
    if (started_) domain.energy.externalWork += g.dot(firstMoment - previousFirstMoment_);
    previousFirstMoment_ = firstMoment;
    started_ = true;
  }

private:
  double acceleration_ = 9.81;
  Eigen::Vector3d direction_ = -Eigen::Vector3d::UnitZ();
  std::string setId_;
  std::vector<std::uint32_t> elements_;
  bool started_ = false;
  Eigen::Vector3d previousFirstMoment_ = Eigen::Vector3d::Zero();
};

} // namespace

// Registers the plugin under its Id with aliases, a one-line description and its attributes.
// The registration runs when the program starts: no list of plugins to edit anywhere.
GRANOO_REGISTER_PLUGIN(ApplyGravity, "ApplyGravity", ({"ApplyGravity3D"}),
                       "Adds the weight m g (Acceleration along Direction) to every element of "
                       "a set", (attributes))
