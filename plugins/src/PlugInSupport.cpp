#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/PeriodicBox.hpp"

#include "GranOO/Util/StringConversion.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

namespace Plugins {

using Util::StringConversion;

const Util::AttributeSpec& FindSpec(const std::vector<Util::AttributeSpec>& specs,
                                    const std::string& name) {
  for (const Util::AttributeSpec& spec : specs)
    if (spec.name == name) return spec;
  throw Util::Error("internal: attribute '" + name + "' is not declared by the plugin");
}

namespace {

template <class T, class Parse>
T ReadWith(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
           const std::string& name, Parse parse) {
  const Util::AttributeSpec& spec = FindSpec(specs, name);
  if (element.Has(name) || spec.IsRequired()) return element.Get<T>(name);
  const std::optional<T> value = parse(*spec.defaultValue);
  if (!value)
    throw Util::Error("internal: default '" + *spec.defaultValue + "' of " + name +
                      " is not a " + spec.type);
  return *value;
}

} // namespace

double ReadDouble(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
                  const std::string& name) {
  return ReadWith<double>(element, specs, name, StringConversion::ToDouble);
}

int ReadInt(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
            const std::string& name) {
  return ReadWith<int>(element, specs, name, StringConversion::ToInt);
}

bool ReadBool(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
              const std::string& name) {
  return ReadWith<bool>(element, specs, name, StringConversion::ToBool);
}

std::string ReadString(const Util::XmlElement& element,
                       const std::vector<Util::AttributeSpec>& specs, const std::string& name) {
  return ReadWith<std::string>(element, specs, name,
                               [](const std::string& text) { return std::optional(text); });
}

void Require(bool ok, const Util::XmlElement& element, const std::string& attribute,
             const std::string& message, const std::string& hint) {
  if (!ok) throw Util::Error(message, element.Where(attribute), hint);
}

int ReadAxis(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
             const std::string& name) {
  const std::string text = ReadString(element, specs, name);
  const int axis = text.size() == 1 ? DEM::PeriodicBox::AxisOf(text[0]) : -1;
  Require(axis >= 0, element, name, "'" + text + "' is not an axis", "X, Y or Z");
  return axis;
}

std::string Text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string IterationFile(const DEM::ComputeProblem& problem, const std::string& name,
                          std::int64_t iteration, const std::string& extension) {
  char number[24];
  std::snprintf(number, sizeof number, "%08lld", static_cast<long long>(iteration));
  return problem.OutputPath(name + "_" + number + extension);
}

std::string ReadFilePrefix(const Util::XmlElement& element,
                           const std::vector<Util::AttributeSpec>& specs, const std::string& name) {
  const std::string prefix = ReadString(element, specs, name);
  Require(!prefix.empty() && prefix.find_first_of("/\\") == std::string::npos, element, name,
          "the file name prefix must be a plain, non-empty name, not '" + prefix + "'",
          "the files go to OutDir; write e.g. " + name + "=\"Tension\"");
  return prefix;
}

std::vector<std::uint32_t> ElementIndices(const DEM::DiscreteDomain& domain,
                                          const std::string& id) {
  return domain.GetElementSet(id).Items();
}

double MeanSphereRadius(const DEM::DiscreteDomain& domain,
                        const std::vector<std::uint32_t>& members) {
  double sum = 0., count = 0.;
  for (const std::uint32_t i : members)
    if (!domain.Elements().IsPlane(i)) sum += domain.Elements().radius[i], count += 1.;
  return count > 0. ? sum / count : 1.;
}

Util::Error CannotFollowRemoval(const std::string& plugin, const std::string& why) {
  return Util::Error(plugin + " cannot follow the removal of elements: " + why, {},
                     "remove the deletion (DetectWear RemoveAxis) or this plugin from the run");
}

void SumKineticEnergy(DEM::DiscreteDomain& domain) {
  const DEM::ElementArrays& e = domain.Elements();
  double linear = 0., angular = 0.;
  for (std::size_t i = 0; i < e.Size(); ++i) {
    linear += DEM::KineticEnergyOf(e.mass[i], e.velocity.Get(i).squaredNorm());
    angular += DEM::KineticEnergyOf(e.inertia[i], e.angularVelocity.Get(i).squaredNorm());
  }
  domain.energy.kineticLinear = linear;
  domain.energy.kineticAngular = angular;
}

Eigen::Vector3d RotationVector(const Eigen::Quaterniond& quaternion) {
  Eigen::Quaterniond q = quaternion.normalized();
  if (q.w() < 0.) q.coeffs() = -q.coeffs(); // same rotation, angle in [0, pi]
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm(); // sin(angle/2)
  if (s < 1e-8) return 2. * v; // angle = 2 asin(s) = 2 s (1 + s^2/6 + ...): exact to 1e-17
  return v * (2. * std::atan2(s, q.w()) / s);
}

} // namespace Plugins
