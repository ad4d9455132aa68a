// CreatePlane: adds a plane element (the lapping tool of thesis §4.3.1) in a new element set:
// the half-space behind the plane through Point with outward normal Normal. Its motion is
// imposed (infinite mass): give it a velocity with SetVelocity or a BoundaryCondition, and its
// contacts with spheres a law in ApplyContactLoad (Hertz plane/sphere, thesis eq 4.7).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

#include <array>
#include <cmath>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Set", "string", std::nullopt, "", "Id of the new element set holding the plane"},
    {"PointX", "double", "0", "m", "a point of the plane, X"},
    {"PointY", "double", "0", "m", "a point of the plane, Y"},
    {"PointZ", "double", "0", "m", "a point of the plane, Z"},
    {"NormalX", "double", "0", "", "outward normal (any length > 0), X"},
    {"NormalY", "double", "1", "", "outward normal, Y"},
    {"NormalZ", "double", "0", "", "outward normal, Z"},
};

class CreatePlane final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    setId_ = ReadString(element, attributeSpecs, "Set");
    where_ = element.Where("Set");
    const std::array<const char*, 3> point{"PointX", "PointY", "PointZ"};
    const std::array<const char*, 3> normal{"NormalX", "NormalY", "NormalZ"};
    for (int k = 0; k < 3; ++k) {
      point_[k] = ReadDouble(element, attributeSpecs, point[k]);
      normal_[k] = ReadDouble(element, attributeSpecs, normal[k]);
      Require(std::isfinite(point_[k]), element, point[k], "the point is not finite", "in m");
      Require(std::isfinite(normal_[k]), element, normal[k], "the normal is not finite",
              "e.g. NormalY=\"1\"");
    }
    Require(normal_.norm() > 0., element, "NormalX", "the normal is zero",
            "give the plane's outward normal, e.g. NormalY=\"1\" for a tool below the part");
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    if (domain.HasElementSet(setId_))
      throw Util::Error("the element set '" + setId_ + "' exists already", where_,
                        "give the plane a new set");
    const std::uint32_t plane = domain.AddPlane(point_, normal_);
    domain.CreateElementSet(setId_).Add(plane);
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info) << "CreatePlane: element " << plane << " in '"
                                           << setId_ << "'";
  }

private:
  std::string setId_;
  Util::SourceLocation where_;
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero(), normal_ = Eigen::Vector3d::UnitY();
};

} // namespace

GRANOO_REGISTER_PLUGIN(CreatePlane, "CreatePlane", ({}),
                       "Adds a plane element (a rigid half-space of imposed motion, the lapping "
                       "tool) in a new element set",
                       (attributeSpecs))

} // namespace Plugins
