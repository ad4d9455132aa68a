// SetVelocity (SetVelocity3D): gives the elements of a set a rigid-body velocity about the
// centroid c of their positions, the initial condition of the dynamic tests of thesis §3.5
// (a face set in motion, then released):
//
//   v_i = V + Omega x (x_i - c),     omega_i = Omega
//
// The kinetic energy of the domain (eq D.8, sphere inertia 2/5 m r^2) is summed again so that
// the Energy sensor and Check start from the state it creates.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

#include <array>
#include <cmath>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Set", "string", "Global", "", "Id of the element set"},
    {"VelocityX", "double", "0", "m/s", "linear velocity V of the set, X component"},
    {"VelocityY", "double", "0", "m/s", "linear velocity V, Y component"},
    {"VelocityZ", "double", "0", "m/s", "linear velocity V, Z component"},
    {"AngularVelocityX", "double", "0", "rad/s",
     "angular velocity Omega of the set about its centroid, X component"},
    {"AngularVelocityY", "double", "0", "rad/s", "angular velocity Omega, Y component"},
    {"AngularVelocityZ", "double", "0", "rad/s", "angular velocity Omega, Z component"},
};

class SetVelocity final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    setId_ = ReadString(element, attributeSpecs, "Set");
    setWhere_ = element.Where("Set");
    const std::array<const char*, 3> linear{"VelocityX", "VelocityY", "VelocityZ"};
    const std::array<const char*, 3> angular{"AngularVelocityX", "AngularVelocityY",
                                             "AngularVelocityZ"};
    for (int k = 0; k < 3; ++k) {
      velocity_[k] = ReadDouble(element, attributeSpecs, linear[k]);
      angularVelocity_[k] = ReadDouble(element, attributeSpecs, angular[k]);
      Require(std::isfinite(velocity_[k]), element, linear[k], "the velocity is not finite",
              "give a number in m/s");
      Require(std::isfinite(angularVelocity_[k]), element, angular[k],
              "the angular velocity is not finite", "give a number in rad/s");
    }
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    DEM::ElementArrays& e = domain.Elements();
    const std::vector<std::uint32_t> set = ElementIndices(domain, setId_);
    if (set.empty())
      throw Util::Error("the element set '" + setId_ + "' is empty", setWhere_,
                        "give a set with elements");
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::uint32_t i : set) centroid += e.position.Get(i);
    centroid /= static_cast<double>(set.size());
    for (std::uint32_t i : set) {
      e.velocity.Set(i, velocity_ + angularVelocity_.cross(e.position.Get(i) - centroid));
      e.angularVelocity.Set(i, angularVelocity_);
    }
    SumKineticEnergy(domain);
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info)
          << "SetVelocity: " << set.size() << " elements of '" << setId_ << "', kinetic energy "
          << Text(domain.energy.Kinetic()) << " J";
  }

private:
  std::string setId_;
  Util::SourceLocation setWhere_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angularVelocity_ = Eigen::Vector3d::Zero();
};

} // namespace

GRANOO_REGISTER_PLUGIN(SetVelocity, "SetVelocity", ({"SetVelocity3D"}),
                       "Gives the elements of a set a rigid-body velocity V + Omega x (x - c) "
                       "about their centroid c (initial condition of dynamic tests)",
                       (attributeSpecs))

} // namespace Plugins
